// The triangles the GPU tracer traces (app/scene/TracedTriangles): a transformed box's
// twelve against its six faces (rt::boxFaces), and the meshes' with their object numbers.
#include "scene/TracedTriangles.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

using namespace rt;

namespace {

// A box turned, stretched and (optionally) mirrored.
Box transformedBox(bool mirrored)
{
    Box box {{-1, -0.5, 0}, {2, 1, 0.5}, 3, Transform {}};
    const glm::dmat3 rotation(glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(glm::dvec3(1, 2, -1))));
    box.transform->linear = rotation * glm::dmat3(glm::dvec3(1.5, 0, 0), glm::dvec3(0.3, 1, 0), glm::dvec3(0, 0, 2));
    if (mirrored)
        box.transform->linear[0] = -box.transform->linear[0];
    box.transform->translation = {4, -1, 2};
    return box;
}

// Where plane `face` has (u, v): point + u width + v height.
glm::dvec3 onFace(const Plane &face, const glm::dvec2 &uv)
{
    return face.point + uv.x * face.width + uv.y * face.height;
}

} // namespace

class TracedTrianglesTest : public QObject {
    Q_OBJECT

private slots:
    void boxTrianglesCarryTheirFacesCornersAndTexture()
    {
        // Each face's two triangles: vertices at the face's corners with the face's (u, v)
        // there (so a point's interpolated (u, v) is the face's own), turning around the
        // face's outward normal, carrying the box's material and the given object number.
        for (bool mirrored : {false, true}) {
            const Box box = transformedBox(mirrored);
            const std::array<Plane, 6> faces = boxFaces(box);
            const std::array<TracedTriangle, 12> triangles = boxTriangles(box, 17);
            for (std::size_t t = 0; t < triangles.size(); ++t) {
                const TracedTriangle &triangle = triangles[t];
                const Plane &face = faces[t / 2];
                const glm::dvec3 outward = glm::normalize(glm::cross(face.width, face.height));
                const glm::dvec3 geometric = glm::normalize(glm::cross(
                    triangle.vertices[1] - triangle.vertices[0], triangle.vertices[2] - triangle.vertices[0]));
                QVERIFY(glm::length(geometric - outward) < 1e-12);
                for (std::size_t k = 0; k < 3; ++k) {
                    QVERIFY(glm::length(triangle.vertices[k] - onFace(face, triangle.uvs[k])) < 1e-12);
                    QVERIFY(glm::length(triangle.normals[k] - outward) < 1e-12);
                }
                QCOMPARE(triangle.material, 3);
                QCOMPARE(triangle.object, 17);
            }
            // The two triangles of a face cover it: together their areas are the face's.
            for (std::size_t f = 0; f < faces.size(); ++f) {
                double area = 0.0;
                for (std::size_t t = 2 * f; t < 2 * f + 2; ++t) {
                    const TracedTriangle &tri = triangles[t];
                    area += 0.5
                        * glm::length(glm::cross(tri.vertices[1] - tri.vertices[0], tri.vertices[2] - tri.vertices[0]));
                }
                QVERIFY(std::abs(area - glm::length(glm::cross(faces[f].width, faces[f].height))) < 1e-12);
            }
        }
    }

    void sceneTrianglesAreTheMeshesThenTheTransformedBoxes()
    {
        // Object numbers (docs/views.md): spheres, planes, boxes (all of them, in file
        // order), then meshes, one per mesh; the axis-aligned boxes stay on the slab path.
        Scene scene;
        scene.materials.resize(4);
        scene.spheres.resize(2);
        scene.planes.resize(1);
        scene.boxes = {Box {{0, 0, 0}, {1, 1, 1}, 0, {}}, transformedBox(false), Box {{2, 2, 2}, {3, 3, 3}, 1, {}}};
        scene.meshes = {Mesh {"a.obj", 2, {}, 0, 1}, Mesh {"b.obj", 1, {}, 1, 2}};
        Triangle triangle;
        triangle.vertices = {glm::dvec3(0, 0, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0)};
        triangle.normals = {glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1), glm::dvec3(0, 0, 1)};
        Triangle second = triangle;
        second.mesh = 1;
        scene.triangles = {triangle, second, second};
        QCOMPARE(axisAlignedBoxCount(scene), 2);
        QVERIFY(hasTracedTriangles(scene));
        const TracedTriangleList traced(scene);
        QCOMPARE(traced.size(), std::size_t(3 + 12));
        QCOMPARE(traced[0].object, 2 + 1 + 3 + 0);
        QCOMPARE(traced[0].material, 2);
        QCOMPARE(traced[2].object, 2 + 1 + 3 + 1);
        QCOMPARE(traced[2].material, 1);
        for (std::size_t t = 3; t < traced.size(); ++t) {
            QCOMPARE(traced[t].object, 2 + 1 + 1); // the second box
            QCOMPARE(traced[t].material, 3);
        }
        scene.triangles = {};
        scene.meshes.clear();
        scene.boxes[1].transform.reset();
        QVERIFY(!hasTracedTriangles(scene));
    }
};

QTEST_APPLESS_MAIN(TracedTrianglesTest)
#include "test_traced_triangles.moc"
