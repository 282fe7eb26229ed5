// The bounding hierarchy's build and refit (app/hierarchy): its invariants on random and
// degenerate inputs and after spheres move, and the stackless layout's walk. The traversal
// itself is checked against brute force in both tracers by test_ray_renderer and
// test_shader_numerics.
#include "hierarchy/BoundingHierarchy.h"
#include "hierarchy/EmbreeHierarchy.h"
#include "hierarchy/SceneHierarchy.h"

#include <QtTest>

#include <functional>
#include <random>
#include <vector>

using namespace rt;

namespace {

std::vector<Bounds> randomSpheres(int count, unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> position(-50.0, 50.0), radius(0.01, 2.0);
    std::vector<Bounds> result;
    result.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i)
        result.push_back(sphereBounds({{position(random), position(random), position(random)}, radius(random), 0}));
    return result;
}

// Every invariant of a built hierarchy over `primitives`, or the first one broken.
QString brokenInvariant(const BoundingHierarchy &h, const std::vector<Bounds> &primitives, int maxLeafSize)
{
    if (primitives.empty())
        return h.nodes.empty() ? QString() : QStringLiteral("nodes for no primitives");
    std::vector<int> leafOf(primitives.size(), 0);
    const int n = static_cast<int>(h.nodes.size());
    for (int i = 0; i < n; ++i) {
        const HierarchyNode &node = h.nodes[static_cast<std::size_t>(i)];
        if (node.skip != -1 && (node.skip <= i || node.skip > n))
            return QStringLiteral("node %1: skip %2 does not lead forward").arg(i).arg(node.skip);
        if (node.count == 0) {
            // Inner: its children are i + 1 and the first child's skip, both inside it.
            const int lower = i + 1, upper = h.nodes[static_cast<std::size_t>(lower)].skip;
            if (lower >= n || upper <= lower || upper >= n)
                return QStringLiteral("node %1: children %2, %3 not in the layout").arg(i).arg(lower).arg(upper);
            if (h.nodes[static_cast<std::size_t>(upper)].skip != node.skip)
                return QStringLiteral("node %1: second child does not end where it ends").arg(i);
            for (int child : {lower, upper}) {
                if (!node.bounds.contains(h.nodes[static_cast<std::size_t>(child)].bounds))
                    return QStringLiteral("node %1 does not contain child %2").arg(i).arg(child);
            }
            continue;
        }
        if (node.count > maxLeafSize)
            return QStringLiteral("leaf %1 holds %2 > %3").arg(i).arg(node.count).arg(maxLeafSize);
        for (int k = node.first; k < node.first + node.count; ++k) {
            const int primitive = h.order[static_cast<std::size_t>(k)];
            ++leafOf[static_cast<std::size_t>(primitive)];
            if (!node.bounds.contains(primitives[static_cast<std::size_t>(primitive)]))
                return QStringLiteral("leaf %1 does not contain primitive %2").arg(i).arg(primitive);
        }
    }
    for (std::size_t p = 0; p < primitives.size(); ++p) {
        if (leafOf[p] != 1)
            return QStringLiteral("primitive %1 is in %2 leaves").arg(p).arg(leafOf[p]);
    }
    return {};
}

// The nodes a walk that enters every node visits, in order (the shader's loop with every
// slab test passing): each node exactly once, or an empty list when it loops or jumps off.
std::vector<int> walkEnteringEverything(const std::vector<HierarchyNode> &nodes)
{
    std::vector<int> visited;
    for (int node = nodes.empty() ? -1 : 0; node >= 0;) {
        if (node >= static_cast<int>(nodes.size()) || visited.size() > nodes.size())
            return {};
        visited.push_back(node);
        node = nodes[static_cast<std::size_t>(node)].count == 0 ? node + 1 : nodes[static_cast<std::size_t>(node)].skip;
    }
    return visited;
}

// Both builders, each asked directly (buildHierarchy picks between them by size): their
// trees must keep the same invariants.
struct NamedBuilder {
    const char *name;
    std::function<BoundingHierarchy(const std::vector<Bounds> &, int)> build;
};
std::vector<NamedBuilder> builders()
{
    return {{"binned SAH", buildBinnedSahHierarchy},
        {"Embree", [](const std::vector<Bounds> &primitives, int leafSize) {
             std::optional<BoundingHierarchy> built = buildHierarchyWithEmbree(primitives, leafSize);
             if (!built)
                 throw std::runtime_error("Embree did not build the hierarchy");
             return std::move(*built);
         }}};
}

// A scene of spheres, axis-aligned boxes, boxes with a transform and two meshes of random
// triangles (fixed seed): the triangle subtree's cases.
Scene sceneWithTriangles(unsigned seed)
{
    Scene scene;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> position(-20.0, 20.0), size(0.05, 1.5);
    scene.materials.resize(3);
    for (int i = 0; i < 120; ++i)
        scene.spheres.push_back({{position(random), position(random), position(random)}, 0.4, 0});
    for (int i = 0; i < 9; ++i) {
        const glm::dvec3 p(position(random), position(random), position(random));
        Box box {p, p + glm::dvec3(0.7), 1, {}};
        if (i % 3 == 0)
            box.transform = Transform {glm::dmat3(1.0, 0.4, 0.0, -0.4, 1.0, 0.2, 0.0, 0.1, 1.5), {1.0, -2.0, 0.5}};
        scene.boxes.push_back(box);
    }
    for (int mesh = 0; mesh < 2; ++mesh) {
        const int first = static_cast<int>(scene.triangles.size());
        for (int i = 0; i < 400; ++i) {
            Triangle t;
            const glm::dvec3 p(position(random), position(random), position(random));
            t.vertices = {p, p + glm::dvec3(size(random), 0.0, size(random)), p + glm::dvec3(0.0, size(random), 0.1)};
            t.mesh = mesh;
            scene.triangles.push_back(t);
        }
        scene.meshes.push_back({"mesh.obj", 2, {}, first, 400});
    }
    return scene;
}

// Every triangle of h.triangles in exactly one triangle leaf, whose bounds contain it;
// triangle leaves hold nothing else. Empty when all is well, else what is broken.
QString brokenTriangleLeaves(const SceneHierarchy &h)
{
    std::vector<int> leafOf(h.triangles.size(), 0);
    for (std::size_t i = 0; i < h.nodes.size(); ++i) {
        const HierarchyNode &node = h.nodes[i];
        if (node.count == 0 || node.kind != static_cast<int>(PrimitiveKind::Triangle))
            continue;
        for (int k = node.first; k < node.first + node.count; ++k) {
            const int triangle = h.triangleOrder.at(static_cast<std::size_t>(k));
            ++leafOf.at(static_cast<std::size_t>(triangle));
            if (!node.bounds.contains(triangleBounds(h.triangles[static_cast<std::size_t>(triangle)])))
                return QStringLiteral("leaf %1 does not contain triangle %2").arg(i).arg(triangle);
        }
    }
    for (std::size_t t = 0; t < leafOf.size(); ++t) {
        if (leafOf[t] != 1)
            return QStringLiteral("triangle %1 is in %2 leaves").arg(t).arg(leafOf[t]);
    }
    return {};
}

} // namespace

class BoundingHierarchyTest : public QObject {
    Q_OBJECT

private slots:
    void randomSpheresGiveAValidHierarchy()
    {
        for (const NamedBuilder &builder : builders()) {
            for (int leafSize : {1, 4, 15}) {
                for (int count : {1, 2, 3, 17, 1000, 20000}) {
                    const std::vector<Bounds> primitives
                        = randomSpheres(count, static_cast<unsigned>(count + leafSize));
                    const BoundingHierarchy h = builder.build(primitives, leafSize);
                    const QString broken = brokenInvariant(h, primitives, leafSize);
                    QVERIFY2(broken.isEmpty(),
                        qPrintable(QStringLiteral("%1: %2 spheres, leaves of %3: %4")
                                       .arg(builder.name)
                                       .arg(count)
                                       .arg(leafSize)
                                       .arg(broken)));
                }
            }
        }
    }

    void objectsAllAtOnePointStillMakeSmallLeaves()
    {
        const std::vector<Bounds> primitives(5000, sphereBounds({{3.0, -2.0, 7.0}, 0.5, 0}));
        for (const NamedBuilder &builder : builders()) {
            const BoundingHierarchy h = builder.build(primitives, 4);
            const QString broken = brokenInvariant(h, primitives, 4);
            QVERIFY2(broken.isEmpty(), qPrintable(QString(builder.name) + ": " + broken));
            qInfo("%s, 5000 identical spheres: %zu nodes", builder.name, h.nodes.size());
        }
    }

    void oneHugeObjectAmongTinyOnesStaysValid()
    {
        std::vector<Bounds> primitives = randomSpheres(3000, 7);
        primitives.push_back(sphereBounds({{0.0, -1e6, 0.0}, 1e6, 0})); // a ground sphere
        primitives.push_back(sphereBounds({{1e-3, 0.0, 0.0}, 1e-9, 0}));
        for (const NamedBuilder &builder : builders()) {
            const BoundingHierarchy h = builder.build(primitives, 4);
            const QString broken = brokenInvariant(h, primitives, 4);
            QVERIFY2(broken.isEmpty(), qPrintable(QString(builder.name) + ": " + broken));
        }
    }

    void emptyAndFlatInputsAreHandled()
    {
        // Zero-volume bounds (planes in a coordinate plane), all in one plane.
        std::vector<Bounds> flat;
        flat.reserve(300);
        for (int i = 0; i < 300; ++i)
            flat.push_back(planeBounds({{i * 1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}, 0}));
        for (const NamedBuilder &builder : builders()) {
            QVERIFY(builder.build({}, 4).nodes.empty());
            const BoundingHierarchy h = builder.build(flat, 2);
            QVERIFY2(brokenInvariant(h, flat, 2).isEmpty(), qPrintable(brokenInvariant(h, flat, 2)));
        }
    }

    void leafSizeOutsideTheGpuEncodingIsRefused()
    {
        QVERIFY_EXCEPTION_THROWN(buildHierarchy(randomSpheres(10, 1), 0), std::invalid_argument);
        QVERIFY_EXCEPTION_THROWN(buildHierarchy(randomSpheres(10, 1), maxHierarchyLeafSize + 1), std::invalid_argument);
    }

    void theLayoutVisitsEachNodeOnceAndKeepsTheTree()
    {
        Scene scene;
        std::mt19937 random(11);
        std::uniform_real_distribution<double> position(-20.0, 20.0);
        for (int i = 0; i < 700; ++i)
            scene.spheres.push_back({{position(random), position(random), position(random)}, 0.3, 0});
        for (int i = 0; i < 90; ++i) {
            const glm::dvec3 p(position(random), position(random), position(random));
            scene.boxes.push_back({p, p + glm::dvec3(0.5), 0});
        }
        scene.planes.push_back({{0.0, -21.0, 0.0}, {40.0, 0.0, 0.0}, {0.0, 0.0, -40.0}, 0});
        const SceneHierarchy h = buildSceneHierarchy(scene);
        QCOMPARE(h.sphereOrder.size(), scene.spheres.size());
        QCOMPARE(h.planeOrder.size(), scene.planes.size());
        QCOMPARE(h.boxOrder.size(), scene.boxes.size());
        const std::vector<int> visited = walkEnteringEverything(h.nodes);
        QCOMPARE(visited.size(), h.nodes.size());
        // The same leaves, each once, with its kind's objects.
        int sphereSlots = 0, boxSlots = 0, planeSlots = 0;
        for (const HierarchyNode &node : h.nodes) {
            if (node.count == 0)
                continue;
            (node.kind == static_cast<int>(PrimitiveKind::Sphere)       ? sphereSlots
                    : node.kind == static_cast<int>(PrimitiveKind::Box) ? boxSlots
                                                                        : planeSlots)
                += node.count;
        }
        QCOMPARE(sphereSlots, 700);
        QCOMPARE(boxSlots, 90);
        QCOMPARE(planeSlots, 1);
    }

    void refitAfterSpheresMoveKeepsEveryInvariant()
    {
        // A moving scene's tree (RayRenderer::updateSpheres): refitted to spheres that
        // moved, every leaf and inner node again bounds what is under it; refitted to
        // spheres that did not move, it is the build's own tree, bound for bound.
        Scene scene;
        std::mt19937 random(11);
        std::uniform_real_distribution<double> position(-20.0, 20.0), step(-8.0, 8.0);
        for (int i = 0; i < 200; ++i)
            scene.spheres.push_back({{position(random), position(random), position(random)}, 0.5, 0});
        SceneHierarchy h = buildSceneHierarchy(scene, {true, false, false});
        const SceneHierarchy built = h;
        refitSceneHierarchy(h, scene);
        for (std::size_t i = 0; i < h.nodes.size(); ++i) {
            QCOMPARE(h.nodes[i].bounds.lo, built.nodes[i].bounds.lo);
            QCOMPARE(h.nodes[i].bounds.hi, built.nodes[i].bounds.hi);
        }
        for (int i = 0; i < 200; i += 7)
            scene.spheres[static_cast<std::size_t>(i)].center += glm::dvec3(step(random), step(random), step(random));
        refitSceneHierarchy(h, scene);
        std::vector<Bounds> moved;
        moved.reserve(scene.spheres.size());
        for (const Sphere &sphere : scene.spheres)
            moved.push_back(sphereBounds(sphere));
        const QString broken = brokenInvariant({h.nodes, h.sphereOrder}, moved, sceneLeafSize);
        QVERIFY2(broken.isEmpty(), qPrintable(broken));
        // The build's tree no longer bounds them: the refit was needed.
        QVERIFY(!brokenInvariant({built.nodes, built.sphereOrder}, moved, sceneLeafSize).isEmpty());
    }

    void trianglesAreLeavesOfTheirOwnSubtree()
    {
        // Triangles (the meshes', then twelve for each box with a transform) are a fourth
        // kind, chained after the others: each in exactly one leaf of kind Triangle that
        // contains it; the axis-aligned boxes alone are box leaves.
        const Scene scene = sceneWithTriangles(5);
        const SceneHierarchy h = buildSceneHierarchy(scene);
        QCOMPARE(h.triangles.size(), scene.triangles.size() + 12 * 3);
        QCOMPARE(h.triangleOrder.size(), h.triangles.size());
        QCOMPARE(h.boxOrder.size(), std::size_t(6));
        for (int box : h.boxOrder)
            QVERIFY(!scene.boxes[static_cast<std::size_t>(box)].transform);
        const QString broken = brokenTriangleLeaves(h);
        QVERIFY2(broken.isEmpty(), qPrintable(broken));
        // The walk that enters everything still visits each node once (the chain holds).
        QCOMPARE(walkEnteringEverything(h.nodes).size(), h.nodes.size());
        // A scene of triangles alone (one transformed box) is a valid tree of them.
        Scene box;
        box.materials.resize(1);
        box.boxes.push_back(
            {{0, 0, 0}, {1, 2, 3}, 0, Transform {glm::dmat3(0.0, 1.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0), {}}});
        const SceneHierarchy boxTree = buildSceneHierarchy(box);
        std::vector<Bounds> bounds;
        for (const TracedTriangle &t : boxTree.triangles)
            bounds.push_back(triangleBounds(t));
        const QString brokenBox = brokenInvariant({boxTree.nodes, boxTree.triangleOrder}, bounds, sceneLeafSize);
        QVERIFY2(brokenBox.isEmpty(), qPrintable(brokenBox));
        QCOMPARE(bounds.size(), std::size_t(12));
    }

    void refitWithTrianglesKeepsEveryInvariant()
    {
        // Spheres move, triangles stay: the refit recomputes the triangle leaves from the
        // tree's triangles (the same bounds as built) and the sphere leaves from the moved
        // spheres, and the chain of subtrees holds.
        Scene scene = sceneWithTriangles(6);
        SceneHierarchy h = buildSceneHierarchy(scene);
        const SceneHierarchy built = h;
        std::mt19937 random(3);
        std::uniform_real_distribution<double> step(-8.0, 8.0);
        for (Sphere &sphere : scene.spheres)
            sphere.center += glm::dvec3(step(random), step(random), step(random));
        refitSceneHierarchy(h, scene);
        QVERIFY2(brokenTriangleLeaves(h).isEmpty(), qPrintable(brokenTriangleLeaves(h)));
        for (std::size_t i = 0; i < h.nodes.size(); ++i) {
            if (h.nodes[i].kind == static_cast<int>(PrimitiveKind::Triangle)) {
                QCOMPARE(h.nodes[i].bounds.lo, built.nodes[i].bounds.lo);
                QCOMPARE(h.nodes[i].bounds.hi, built.nodes[i].bounds.hi);
            }
            if (h.nodes[i].count > 0 && h.nodes[i].kind == static_cast<int>(PrimitiveKind::Sphere)) {
                for (int k = h.nodes[i].first; k < h.nodes[i].first + h.nodes[i].count; ++k)
                    QVERIFY(h.nodes[i].bounds.contains(sphereBounds(
                        scene.spheres[static_cast<std::size_t>(h.sphereOrder[static_cast<std::size_t>(k)])])));
            }
        }
    }

    void buildOfAHundredThousandSpheresIsQuick()
    {
        // Not a timed test: prints the build time for the note; checks the result.
        const std::vector<Bounds> primitives = randomSpheres(100000, 3);
        for (const NamedBuilder &builder : builders()) {
            QElapsedTimer timer;
            timer.start();
            const BoundingHierarchy h = builder.build(primitives, sceneLeafSize);
            qInfo("%s, 100 000 spheres: %zu nodes in %lld ms", builder.name, h.nodes.size(),
                static_cast<long long>(timer.elapsed()));
            QVERIFY2(brokenInvariant(h, primitives, sceneLeafSize).isEmpty(), "invariant");
        }
    }
};

QTEST_APPLESS_MAIN(BoundingHierarchyTest)
#include "test_bounding_hierarchy.moc"
