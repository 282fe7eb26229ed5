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
    // Snell: sin(theta_t) = sin(theta_i) / eta.
    float sin2_t = (1.0 - cosi * cosi) / (eta * eta);
    if (sin2_t >= 1.0) {
        t = vec3(0.0);
        return 1.0;
    }
    float cost = sqrt(1.0 - sin2_t);
    // T = I/eta + (cos(theta_i)/eta - cos(theta_t)) N  (section 5.5, the output term).
    t = normalize(v / eta + (cosi / eta - cost) * n);
    float rs = (cosi - eta * cost) / (cosi + eta * cost);
    float rp = (eta * cosi - cost) / (eta * cosi + cost);
    return 0.5 * (rs * rs + rp * rp);
}
