// The ray tree of one pixel: every ray the queue met while tracing it, in the order it met
// them, with what each found and what it added to the pixel (docs/maths.md, §5.7).
//
// Written by RayTreeRecorder from PixelTracer's own loop, so the contributions are the very
// numbers the reference adds up: contributionSum() is the pixel's value exactly.
#pragma once

#include "reference/RayObserver.h"

#include <glm/vec3.hpp>

#include <limits>
#include <vector>

namespace rt::reference {

struct RayRecord {
    int index = 0; // row in RayTree::rays
    int parent = -1; // the row of the ray whose hit spawned (or, for a shadow ray, tested) it; -1: primary
    int sample = 0; // which of the pixel's samples_per_pixel samples it belongs to
    RayKind kind = RayKind::Primary;
    int depth = 0; // 0 for a primary ray; a shadow ray has its parent's
    // The share of the pixel the ray carries; a shadow ray has its parent's, the weight of
    // the local term it tests.
    double power = 1.0;
    glm::dvec3 origin {0.0};
    glm::dvec3 direction {0.0, 0.0, -1.0}; // unit
    RayDrop dropped = RayDrop::None; // not queued, so never traced: none of the fields below

    // What the ray met. A queue ray: the first surface (end at the hit) or nothing (the sky:
    // object -1, distance infinite). A shadow ray: the blocker where it was blocked, else
    // it reached the light's sample point (end there, object -1).
    glm::dvec3 end {0.0};
    double distance = std::numeric_limits<double>::infinity();
    int object = -1; // the object-id view's numbering: spheres, planes, boxes, meshes
    int material = -1; // index into Scene::materials, -1 where nothing was hit
    bool entering = false; // the ray met the surface from outside (against its outward normal)

    // Where the hit spawned rays (phong_factor < 1): how its power was split.
    bool split = false;
    PowerSplit powerSplit;

    int light = -1; // a shadow ray's light (index into Scene::lights)
    bool blocked = false; // a shadow ray that met a surface before its light

    glm::dvec3 contribution {0.0}; // what the ray added to its sample's colour

    bool traced() const { return dropped == RayDrop::None; }
    bool reachedSky() const { return traced() && kind != RayKind::Shadow && object < 0; }
};

struct RayTree {
    int pixelX = 0, pixelY = 0; // the pixel, j counted from the top row
    int width = 0, height = 0; // the image it is a pixel of
    int samples = 1; // samples_per_pixel
    std::vector<RayRecord> rays;
    glm::dvec3 value {0.0}; // PixelTracer::pixel's value for the pixel, linear RGB

    // The contributions added up as the tracer adds them: each sample's rays in queue
    // order, the samples summed, then divided by their number. Equal to value, to the bit.
    glm::dvec3 contributionSum() const;
    int shadowRayCount() const;
    int droppedCount() const;
};

} // namespace rt::reference
