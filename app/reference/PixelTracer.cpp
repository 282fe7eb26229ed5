#include "reference/PixelTracer.h"

#include "reference/LightSampling.h"
#include "reference/LocalTerm.h"
#include "reference/Optics.h"
#include "reference/RayOffset.h"
#include "reference/SkyboxLookup.h"
#include "reference/TextureLookup.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace rt::reference {

namespace {

// The first of the queue's three rules that dropped a ray, in the order enqueue asks them.
RayDrop dropReason(bool tooDeep, bool tooWeak)
{
    if (tooDeep)
        return RayDrop::TooDeep;
    if (tooWeak)
        return RayDrop::TooWeak;
    return RayDrop::QueueFull;
}

} // namespace

PixelTracer::PixelTracer(
    const Scene &scene, const SceneIntersector &intersector, const CameraRays &camera, const Effects &effects)
    : m_scene(scene)
    , m_intersector(intersector)
    , m_camera(camera)
    , m_effects(effects)
    , m_queue(scene.render.queueSize)
{
}

glm::dvec3 PixelTracer::pixel(int i, int j)
{
    // Plain mean of the conventions' sub-pixel samples.
    const int n = m_scene.render.samplesPerPixel;
    m_pixelCost = {};
    glm::dvec3 sum(0.0);
    for (int k = 0; k < n; ++k) {
        if (m_observer)
            m_observer->sampleStarted(k);
        sum += traceSample(m_camera.ray(i, j, pixelSampleOffset(k, n)));
    }
    return sum / static_cast<double>(n);
}

std::optional<SurfaceHit> PixelTracer::primaryHit(int i, int j) const
{
    return m_intersector.closestHit(m_camera.ray(i, j, PixelOffset {}));
}

glm::dvec3 PixelTracer::traceSample(const Ray &primary)
{
    // The primary ray always starts the queue (§5.7; conventions: "the primary ray always
    // fits"); the queue's rules below apply to the rays hits spawn.
    glm::dvec3 color(0.0);
    const QueuedRay primaryRay {primary, 1.0, 0};
    m_queue.push(primaryRay);
    if (m_observer)
        m_observer->rayQueued(primaryRay, RayKind::Primary);
    while (!m_queue.empty()) {
        const QueuedRay ray = m_queue.pop();
        ++m_stats.raysTraced;
        ++m_pixelCost.queueRays;
        const std::optional<SurfaceHit> hit = m_intersector.closestHit(ray.ray);
        if (m_observer)
            m_observer->rayTaken(ray, hit);
        const glm::dvec3 added
            = hit ? shadeHit(ray, *hit) : ray.power * skyboxLookup(m_scene.skybox, ray.ray.direction);
        if (m_observer)
            m_observer->contributionAdded(added);
        color += added;
    }
    return color;
}

glm::dvec3 PixelTracer::shadeHit(const QueuedRay &arriving, const SurfaceHit &hit)
{
    const Material &material = m_scene.materials[static_cast<std::size_t>(hit.material)];

    // The side the ray arrives from: against the outward geometric normal N_g it enters
    // (contract, dielectric rule). N_g and the shading normal N_s, which lies on N_g's side,
    // are turned against the ray together (conventions, "Triangles"): offsets follow N_g,
    // shading, reflection and refraction N_s. For every surface but a smooth triangle they
    // are one.
    const bool entering = glm::dot(arriving.ray.direction, hit.normal) < 0.0;
    const double side = entering ? 1.0 : -1.0;
    const Facing facing {side * hit.normal, side * hit.shadingNormal};

    // Local term, where phong_factor > 0 (and the local term is on); "phong" shading and
    // shadows switched off have no shadow test (V = 1).
    glm::dvec3 color(0.0);
    if (material.phongFactor > 0.0 && m_effects.local) {
        ShadingPoint point;
        point.position = hit.point;
        point.normal = facing.shading;
        point.rayDirection = arriving.ray.direction;
        point.diffuse = material.texture >= 0
            ? textureLookup(m_scene.textures[static_cast<std::size_t>(material.texture)], hit.textureUv)
            : material.diffuse;
        const bool shadowTest = m_scene.render.shading == Shading::RayTrace && m_effects.shadows;
        const LightVisibility visibility
            = [&](const Light &light) { return shadowTest ? lightVisibility(light, hit, facing.geometric) : 1.0; };
        color = arriving.power * material.phongFactor * localTerm(material, point, m_scene, visibility);
    }

    // Transport, where phong_factor < 1; "phong" shading draws the first hit only, and
    // reflection switched off spawns nothing (as max_depth 0 would).
    if (material.phongFactor < 1.0 && m_scene.render.shading == Shading::RayTrace && m_effects.reflection)
        spawnRays(arriving, hit, material, entering, facing);
    return color;
}

void PixelTracer::spawnRays(
    const QueuedRay &arriving, const SurfaceHit &hit, const Material &material, bool entering, const Facing &facing)
{
    const glm::dvec3 &direction = arriving.ray.direction;
    const glm::dvec3 &camera = m_scene.camera.position;
    const double q = arriving.power * (1.0 - material.phongFactor);
    const int depth = arriving.depth + 1;

    // Reflected ray: all of q for a mirror (eta 0), the Fresnel share kr for a dielectric,
    // whose relative index is eta entering and 1 / eta leaving (conventions, "Light transport").
    // Both about N_s; a ray that meets N_s from behind (a bent normal seen nearly edge-on)
    // has cos(theta_i) clamped to 0 by refraction(): kr = 1, all of it reflected.
    const glm::dvec3 reflected = reflect(direction, facing.shading);
    // Refraction switched off: a dielectric hands everything on as a mirror does.
    const bool mirror = material.eta == 0.0 || !m_effects.refraction;
    const Refraction fresnel = mirror
        ? Refraction {1.0, std::nullopt}
        : refraction(direction, facing.shading, entering ? material.eta : 1.0 / material.eta);
    if (m_observer)
        m_observer->powerSplit({fresnel.kr, !mirror, !mirror && !fresnel.transmitted});
    const QueuedRay reflectedRay {
        {offsetRayOrigin(hit.point, facing.geometric, reflected, camera, hit.minOffset), reflected}, q * fresnel.kr,
        depth};

    // Energy: the spawned powers must add up to q before any is dropped. They are added by
    // magnitude so that a share below 0 (a kr outside [0, 1]) shows as an error too. q = 0
    // only for a ray of power 0, which min_power 0 lets through and which has nothing to keep.
    const double refractedPower = fresnel.transmitted ? q * (1.0 - fresnel.kr) : 0.0;
    if (q > 0.0) {
        const double spawned = std::abs(reflectedRay.power) + std::abs(refractedPower);
        const double energyError = std::abs(spawned - q) / q;
        m_stats.maxEnergyError = std::max(m_stats.maxEnergyError, energyError);
    }

    if (!fresnel.transmitted) {
        enqueue(reflectedRay, RayKind::Reflected);
        return;
    }

    // Strongest first, the reflected ray first on a tie (contract, queue rules).
    const glm::dvec3 &refracted = *fresnel.transmitted;
    const QueuedRay refractedRay {
        {offsetRayOrigin(hit.point, facing.geometric, refracted, camera, hit.minOffset), refracted}, refractedPower,
        depth};
    if (refractedRay.power > reflectedRay.power) {
        enqueue(refractedRay, RayKind::Refracted);
        enqueue(reflectedRay, RayKind::Reflected);
    } else {
        enqueue(reflectedRay, RayKind::Reflected);
        enqueue(refractedRay, RayKind::Refracted);
    }
}

void PixelTracer::enqueue(const QueuedRay &ray, RayKind kind)
{
    // Dropped is dropped, not redistributed: too deep, too weak, or no room.
    const bool tooDeep = ray.depth > m_scene.render.maxDepth;
    const bool tooWeak = ray.power < m_scene.render.minPower;
    if (tooDeep || tooWeak || m_queue.full()) {
        ++m_stats.raysDropped;
        if (m_observer)
            m_observer->rayDropped(ray, kind, dropReason(tooDeep, tooWeak));
        return;
    }
    m_queue.push(ray);
    if (m_observer)
        m_observer->rayQueued(ray, kind);
}

double PixelTracer::lightVisibility(const Light &light, const SurfaceHit &hit, const glm::dvec3 &facingGeometric)
{
    const glm::dvec3 &point = hit.point;
    // V: the share of the light's shadow rays that reach their target unblocked.
    const int count = shadowRayCount(light);
    m_pixelCost.shadowRays += count;
    int unblocked = 0;
    for (int k = 0; k < count; ++k) {
        const glm::dvec3 target = lightSamplePoint(light, point, k);
        const glm::dvec3 origin
            = offsetRayOrigin(point, facingGeometric, target - point, m_scene.camera.position, hit.minOffset);
        const glm::dvec3 toTarget = target - origin;
        const double distance = glm::length(toTarget);
        const Ray shadowRay {origin, toTarget / distance};
        const bool blocked = m_intersector.blocked(shadowRay, distance);
        if (m_observer)
            m_observer->shadowRayTested(shadowRay, distance, static_cast<int>(&light - m_scene.lights.data()), blocked);
        if (!blocked)
            ++unblocked;
    }
    return static_cast<double>(unblocked) / count;
}

} // namespace rt::reference
