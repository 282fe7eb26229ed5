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
    // Snell: sin(theta_t) = sin(theta_i) / eta, so cos^2(theta_t) = 1 - (1 - cos^2(theta_i)) / eta^2,
    // written for each range of eta in the form without cancellation (tests/test_shader_numerics.cpp):
    // eta >= 1, with s = 1/eta: (1 - s)(1 + s) + (s cos i)^2, non-negative terms, exact at
    // eta = 1 (cos t = cos i, so t = v and kr = 0 even at grazing angles); eta < 1:
    // 1 - (1 - cos i)(1 + cos i) / eta / eta, the product exact near normal incidence where a
    // small eta magnifies rounding, eta divided out twice since eta * eta underflows to 0.
    float cos2_t;
    if (eta >= 1.0) {
        float s = 1.0 / eta;
        cos2_t = (1.0 - s) * (1.0 + s) + (s * cosi) * (s * cosi);
    } else {
        cos2_t = 1.0 - (1.0 - cosi) * (1.0 + cosi) / eta / eta;
    }
    if (cos2_t <= 0.0) { // total internal reflection, the critical angle itself included
        t = vec3(0.0);
        return 1.0;
    }
    float cost = sqrt(cos2_t);
    // T = I/eta + (cos(theta_i)/eta - cos(theta_t)) N  (section 5.5, the output term). For
    // eta < 1 grouped as the tangential part (I + cos(theta_i) N)/eta minus cos(theta_t) N:
    // the document's order cancels terms of size 1/eta in the normal part (to 0, and a NaN
    // from normalize, at normal incidence for eta below ~1e-7).
    // (One normalize of the chosen sum: both sides of a ?: are computed on SIMD hardware.)
    t = normalize(eta >= 1.0 ? v / eta + (cosi / eta - cost) * n : (v + cosi * n) / eta - cost * n);
    float rs = (cosi - eta * cost) / (cosi + eta * cost);
    float rp = (eta * cosi - cost) / (eta * cosi + cost);
    return 0.5 * (rs * rs + rp * rp);
}
