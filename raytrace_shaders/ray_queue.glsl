// The ray queue of section 5.7: QMAX entries, breadth-first, no recursion.

#if defined(FEATURE_TRANSPORT) && !defined(SHADING_PHONG)
// The queue holds QMAX rays, the entries compiled in, which may be fewer than the
// scene's queue_size (the contract's capacity), because the queue's cost grows with its
// entries. The host (app/gl/RayRenderer) traces a feature set's first frame with
// queue_size entries (at most 16: ShaderFeatures' firstFrameQueueEntries), reads from
// the pixels' queue_peak_flags how many they held, and compiles the entries that suffice for the
// frames after; where a later view wants more, it grows them. A pixel whose queue never held more than QMAX rays is traced exactly as with
// queue_size entries; any other pixel sets queue_overflowed (glsl.frag's pixel_flags),
// and the frame is traced again with more entries.
uniform int queue_size;
ray queue[QMAX];
int queue_head;
int queue_count;
int queue_peak; // the most rays the queue held at once
bool queue_overflowed;

// Queue slots are read and written through loops over constant indices: unrolled, each
// slot is a register, and an access is a few selects. A plain queue[i] at a per-lane
// index is a scatter or gather (llvmpipe's rules), which made the queue the largest cost
// of the whole shader.
ray queue_load(int index)
{
    ray r = queue[0];
    for (int k = 1; k < QMAX; ++k) {
        if (k == index)
            r = queue[k];
    }
    return r;
}

// Queues `first`, then `second` if has_second, each dropped where the contract drops it:
// too deep, too weak, or no room left among queue_size entries. Both in one pass over
// the slots: an `if` around a second pass would not save it (llvmpipe's rules).
void enqueue_pair(in ray first, in bool has_second, in ray second)
{
    bool wants_first = first.depth <= max_depth && first.power >= min_power && queue_count < queue_size;
    bool keep_first = wants_first && queue_count < QMAX;
    int first_slot = (queue_head + queue_count) % QMAX;
    int count_after_first = queue_count + (keep_first ? 1 : 0);
    bool wants_second = has_second && second.depth <= max_depth && second.power >= min_power
        && count_after_first < queue_size;
    bool keep_second = wants_second && count_after_first < QMAX;
    int second_slot = (queue_head + count_after_first) % QMAX;
    for (int k = 0; k < QMAX; ++k) {
        if (keep_first && k == first_slot)
            queue[k] = first;
        else if (keep_second && k == second_slot)
            queue[k] = second;
    }
    queue_count = count_after_first + (keep_second ? 1 : 0);
    queue_peak = max(queue_peak, queue_count);
    queue_overflowed = queue_overflowed || (wants_first && !keep_first) || (wants_second && !keep_second);
}

// How full the queue got, for pixel_flags: bit k (k = 0 .. 5) set where it held more
// than 2^k rays at once.
uint queue_peak_flags()
{
    uint flags = 0u;
    for (int k = 0; k < 6; ++k) {
        if (queue_peak > (1 << k))
            flags |= 1u << uint(k);
    }
    return flags;
}
#endif
