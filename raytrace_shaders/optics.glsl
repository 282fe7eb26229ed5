// Reflection and refraction at a smooth surface (design document section 5.5).
// Included by glsl.frag and by the shader unit harness.

// Mirror direction of v about n (unit vectors).
vec3 reflection(in vec3 v, in vec3 n)
{
    return v - 2.0 * dot(n, v) * n;
}

// v: unit incident direction; n: unit normal facing the incident side (n.v < 0);
// cosi = -n.v; eta = n2/n1, the index of the side v goes into relative to the side it
// comes from. Writes the refracted direction t (Snell) and returns the reflectance
// kr = (rs^2 + rp^2)/2 (unpolarised Fresnel); kt = 1 - kr. Under total internal
// reflection kr = 1 and t is zero: there is no refracted ray.
float refraction(in vec3 v, in vec3 n, in float cosi, out vec3 t, in float eta)
{
    // Snell: sin(theta_t) = sin(theta_i) / eta, so cos^2(theta_t) = 1 - sin^2(theta_i) / eta^2,
    // written for each range of eta in the form without cancellation (tests/test_shader_numerics.cpp):
    // eta >= 1, with s = 1/eta: (1 - s)(1 + s) + (s cos i)^2, non-negative terms, exact at
    // eta = 1 (cos t = cos i, so t = v and kr = 0 even at grazing angles). eta < 1: 1 - |T_t|^2,
    // T_t = (v + cos(theta_i) n) / eta the refracted ray's tangential part (length sin(theta_t)),
    // which keeps the digits of sin i (cos i's rounding moves it along n: second order). Not
    // 1 - (1 - cos i)(1 + cos i) / eta^2: near normal incidence, where a small eta leaves the
    // ray just inside its critical angle, that turns one ulp of cos i into 2/eta^2 ulps (0.0035
    // at eta = 1/170: a ray leaving a huge glass sphere 0.85 deg above its surface had
    // cos^2 t 9.2e-4 for 2.2e-4, kr 0.73 for 0.59; tests/data/differential/
    // grazing_glass_ground_eta_170.json). Scaled by 1/eta before it is squared, since sin^2 of
    // a tiny angle underflows; it overflows only where the ray is reflected whole.
    float cos2_t;
    vec3 tangential_t = vec3(0.0);
    if (eta >= 1.0) {
        float s = 1.0 / eta;
        cos2_t = (1.0 - s) * (1.0 + s) + (s * cosi) * (s * cosi);
    } else {
        tangential_t = (v + cosi * n) / eta;
        cos2_t = 1.0 - dot(tangential_t, tangential_t);
    }
    if (cos2_t <= 0.0) { // total internal reflection, the critical angle itself included
        t = vec3(0.0);
        return 1.0;
    }
    float cost = sqrt(cos2_t);
    // T = I/eta + (cos(theta_i)/eta - cos(theta_t)) N  (section 5.5, the output term). For
    // eta < 1 grouped as the tangential part T_t minus cos(theta_t) N: the document's order
    // cancels terms of size 1/eta in the normal part (to 0, and a NaN from normalize, at
    // normal incidence for eta below ~1e-7).
    // (One normalize of the chosen sum: both sides of a ?: are computed on SIMD hardware.)
    t = normalize(eta >= 1.0 ? v / eta + (cosi / eta - cost) * n : tangential_t - cost * n);
    float rs = (cosi - eta * cost) / (cosi + eta * cost);
    float rp = (eta * cosi - cost) / (eta * cosi + cost);
    return 0.5 * (rs * rs + rp * rp);
}
