// llvmpipe's loop budget: all loops of one shader invocation share 65 535 trips, and once
// they are spent every loop ends after its current trip (docs/performance.md, "Triangles").
// A pixel of many samples, light samples and long hierarchy walks can spend them, and its
// later rays are then cut short: a wrong picture, not a slow one. So each loop whose end
// can be told from its state (a walk that has not reached the end, a queue not empty, a
// sample or light-sample loop short of its count) sets loop_cut when it stops early, and
// the pixel says so in glsl.frag's pixel_flags; app/gl/RayRenderer then traces the pass again with the
// pixel's samples split over more draws (sample_first, sample_count), and says so where
// even one sample a draw is cut. No real GPU has such a budget: there no pixel says so.

bool loop_cut;
