#include "bench/PovRayExport.h"

#include "bench/BenchReport.h"
#include "image/ImageFile.h"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <QDir>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

namespace rt {

namespace {

// Seventeen significant digits: the scene's doubles exactly.
std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    return text;
}

std::string vector3(const glm::dvec3 &v)
{
    return "<" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + ">";
}

// POV-Ray's matrix keyword: the images of x, y and z, then the translation.
std::string matrix(const glm::dvec3 &x, const glm::dvec3 &y, const glm::dvec3 &z, const glm::dvec3 &origin)
{
    std::string text = "matrix <";
    for (const glm::dvec3 *row : {&x, &y, &z, &origin})
        text += number(row->x) + ", " + number(row->y) + ", " + number(row->z) + (row == &origin ? ">" : ", ");
    return text;
}

// The unit square of the xy plane, closed (POV-Ray's polygon repeats its first point).
constexpr const char *unitSquare = "polygon { 5, <0, 0>, <1, 0>, <1, 1>, <0, 1>, <0, 0>";

// How an image_map is laid on an object: planar (POV-Ray's default: the xy unit square,
// which the planes' matrix puts where the contract's (u, v) are), spherical, or by the
// mesh2's uv_vectors.
enum class TextureMapping { Planar, Spherical, Uv };

// The suffix of a material's name for each mapping (a textured material is declared once
// per mapping its objects need).
const char *mappingSuffix(TextureMapping mapping)
{
    switch (mapping) {
    case TextureMapping::Spherical:
        return "_sphere";
    case TextureMapping::Uv:
        return "_uv";
    default:
        return "";
    }
}

std::string imageMap(const std::string &fileName, TextureMapping mapping)
{
    // gamma 1: the contract's images are used as stored; interpolate 2: bilinear.
    return std::string(mapping == TextureMapping::Uv ? "uv_mapping " : "") + "image_map { png \"" + fileName
        + "\" gamma 1.0 interpolate 2" + (mapping == TextureMapping::Spherical ? " map_type 1" : "") + " }";
}

std::string textureFile(int index)
{
    return "texture-" + std::to_string(index) + ".png";
}

// The ambient factor that, multiplied by the pigment as POV-Ray does, gives the
// contract's ambient colour (which the diffuse colour does not scale).
double ambientFactor(double ambient, double pigment)
{
    return pigment > 0.0 ? ambient / pigment : 0.0;
}

std::string material(const Material &m, int index, TextureMapping mapping)
{
    const bool dielectric = m.eta > 0.0;
    const double local = m.phongFactor, transported = 1.0 - m.phongFactor;
    std::string pigment;
    std::string ambient;
    if (m.texture >= 0) {
        pigment = imageMap(textureFile(m.texture), mapping);
        ambient = vector3(local * m.ambient);
    } else {
        const glm::dvec3 d = m.diffuse;
        // A dielectric transmits what the local term leaves (transmit, not filter: the
        // transported ray is not tinted by the diffuse colour).
        pigment = dielectric
            ? "color rgbt <" + number(d.r) + ", " + number(d.g) + ", " + number(d.b) + ", " + number(transported) + ">"
            : "color rgb " + vector3(d);
        ambient = vector3(local
            * glm::dvec3(
                ambientFactor(m.ambient.r, d.r), ambientFactor(m.ambient.g, d.g), ambientFactor(m.ambient.b, d.b)));
    }
    // POV-Ray scales ambient and diffuse by the pigment's opacity (1 − transmit), which
    // for a dielectric is already phong_factor.
    const double diffuse = dielectric ? (local > 0.0 ? 1.0 : 0.0) : local;
    const double specular = local * (m.specular.r + m.specular.g + m.specular.b) / 3.0;
    const double roughness = std::clamp(1.0 / std::max(m.shininess, 1e-9), 0.0005, 1.0);
    std::string finish = "ambient rgb " + ambient + " diffuse " + number(diffuse) + " specular " + number(specular)
        + " roughness " + number(roughness);
    if (transported > 0.0) {
        if (dielectric)
            finish += " reflection { 0, " + number(transported) + " fresnel on } conserve_energy";
        else
            finish += " reflection { rgb " + number(transported) + " }";
    }
    std::string text = "#declare Material_" + std::to_string(index) + mappingSuffix(mapping) + " = material {  // "
        + m.name + "\n  texture { pigment { " + pigment + " } finish { " + finish + " } }\n";
    if (dielectric)
        text += "  interior { ior " + number(m.eta) + " }\n";
    return text + "}\n";
}

std::string camera(const Camera &c, int width, int height)
{
    const double aspect = static_cast<double>(width) / height;
    const double horizontal = 2.0 * glm::degrees(std::atan(std::tan(glm::radians(c.fovYDegrees) / 2.0) * aspect));
    // right -x: POV-Ray is left-handed by default; a right vector along −x makes the
    // image's left-to-right run along F × up, as the contract's camera does.
    return "camera {\n  perspective\n  location " + vector3(c.position) + "\n  right -x * " + number(aspect)
        + "\n  up y\n  angle " + number(horizontal) + "\n  sky " + vector3(c.up) + "\n  look_at " + vector3(c.target)
        + "\n}\n";
}

std::string light(const Light &l)
{
    std::string text = "light_source { " + vector3(l.position) + " color rgb " + vector3(l.color);
    if (l.radius > 0.0) {
        // A disc of the light's radius facing each shading point, about `samples` rays.
        const int side = std::max(2, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(l.samples)))));
        text += " area_light <" + number(2.0 * l.radius) + ", 0, 0>, <0, 0, " + number(2.0 * l.radius) + ">, "
            + std::to_string(side) + ", " + std::to_string(side) + " circular orient";
    }
    return text + " }\n";
}

// One face of the sky cube [-1, 1]^3: the corner where the image's bottom-left lies, and
// the directions of its columns and rows, from OpenGL's table 8.19 (s along sc, t = 0
// the top row along −tc): +X s runs along −z, −X along +z, ±Y and +Z along +x, −Z along
// −x; rows run up along +y on the side faces, along −z on +Y and +z on −Y.
struct SkyFace {
    glm::dvec3 corner, columns, rows;
};
const std::array<SkyFace, 6> skyFaces = {{
    {{1, -1, 1}, {0, 0, -2}, {0, 2, 0}}, // +X
    {{-1, -1, -1}, {0, 0, 2}, {0, 2, 0}}, // -X
    {{-1, 1, 1}, {2, 0, 0}, {0, 0, -2}}, // +Y
    {{-1, -1, -1}, {2, 0, 0}, {0, 0, 2}}, // -Y
    {{-1, -1, 1}, {2, 0, 0}, {0, 2, 0}}, // +Z
    {{1, -1, -1}, {-2, 0, 0}, {0, 2, 0}}, // -Z
}};

// The sky is at infinity: a cube this many times the scene's size, centred on the
// camera, shows it without visible parallax to reflected rays.
constexpr double skyDistanceFactor = 1000.0;
// Each face a little larger than its side of the cube, so that no ray slips between two.
constexpr double skyFaceOverlap = 1e-3;

std::string skybox(const Scene &scene, std::vector<PovRayScene::ImageFile> &images)
{
    // The scene's extent from the camera: the farthest object centre or corner, at least 1.
    double extent = 1.0;
    const glm::dvec3 &eye = scene.camera.position;
    for (const Sphere &s : scene.spheres)
        extent = std::max(extent, glm::length(s.center - eye) + s.radius);
    for (const Plane &p : scene.planes)
        extent = std::max(extent, glm::length(p.point - eye) + glm::length(p.width) + glm::length(p.height));
    for (const Box &b : scene.boxes)
        for (const Plane &face : boxFaces(b))
            extent
                = std::max(extent, glm::length(face.point - eye) + glm::length(face.width) + glm::length(face.height));
    for (const Triangle &t : scene.triangles)
        for (const glm::dvec3 &vertex : t.vertices)
            extent = std::max(extent, glm::length(vertex - eye));
    for (const Light &l : scene.lights)
        extent = std::max(extent, glm::length(l.position - eye));
    const double size = skyDistanceFactor * extent;

    std::string text = "// The skybox: six faces that glow with their image and cast no shadow.\n";
    for (std::size_t i = 0; i < skyFaces.size(); ++i) {
        const std::string file = std::string("sky-") + cubeMapFaceNames[i] + ".png";
        images.push_back({file, &scene.skybox->faces[i]});
        const SkyFace &f = skyFaces[i];
        const glm::dvec3 corner = f.corner - 0.5 * skyFaceOverlap * (f.columns + f.rows);
        const glm::dvec3 normal = glm::normalize(glm::cross(f.columns, f.rows));
        text += std::string(unitSquare) + "\n  texture { pigment { " + imageMap(file, TextureMapping::Planar)
            + " } finish { ambient 0 diffuse 0 emission 1 } }\n  "
            + matrix((1.0 + skyFaceOverlap) * f.columns, (1.0 + skyFaceOverlap) * f.rows, normal, corner) + "\n  scale "
            + number(size) + " translate " + vector3(eye) + "\n  no_shadow\n}\n";
    }
    return text;
}

// The corners' positions, normals and texture coordinates of a mesh's triangles, each
// distinct corner once (mesh2 indexes them; a corner shared by several triangles with the
// same normal and texture coordinates is written once).
struct MeshCorners {
    std::vector<std::array<double, 8>> corners; // position, normal, uv
    std::vector<std::array<int, 3>> faces;
};

MeshCorners meshCorners(const TriangleList &triangles, int first, int count)
{
    MeshCorners mesh;
    std::map<std::array<double, 8>, int> indexOf;
    for (int i = first; i < first + count; ++i) {
        const Triangle t = triangles[static_cast<std::size_t>(i)];
        std::array<int, 3> face {};
        for (std::size_t k = 0; k < 3; ++k) {
            const glm::dvec3 &p = t.vertices[k], &n = t.normals[k];
            const glm::dvec2 &uv = t.uvs[k];
            const std::array<double, 8> corner {p.x, p.y, p.z, n.x, n.y, n.z, uv.x, uv.y};
            const auto [found, added] = indexOf.emplace(corner, static_cast<int>(mesh.corners.size()));
            if (added)
                mesh.corners.push_back(corner);
            face[k] = found->second;
        }
        mesh.faces.push_back(face);
    }
    return mesh;
}

// One mesh as POV-Ray's mesh2: its triangles are in world coordinates already (the
// loader applied the transform), smooth where the scene gives vertex normals (a flat
// triangle's three normals are its geometric one, which POV-Ray then draws flat), with the
// triangles' texture coordinates for a textured material (uv_mapping).
std::string mesh2(const Scene &scene, const Mesh &m, const std::string &materialUse)
{
    const MeshCorners mesh = meshCorners(scene.triangles, m.firstTriangle, m.triangleCount);
    const std::size_t count = mesh.corners.size();
    std::string text = "mesh2 {  // " + m.file + ", " + std::to_string(m.triangleCount) + " triangles\n";
    auto list = [&](const char *name, std::size_t offset, std::size_t size) {
        text += std::string("  ") + name + " { " + std::to_string(count);
        for (const auto &corner : mesh.corners) {
            text += ", <" + number(corner[offset]);
            for (std::size_t i = 1; i < size; ++i)
                text += ", " + number(corner[offset + i]);
            text += ">";
        }
        text += " }\n";
    };
    list("vertex_vectors", 0, 3);
    list("normal_vectors", 3, 3);
    list("uv_vectors", 6, 2);
    text += "  face_indices { " + std::to_string(mesh.faces.size());
    for (const auto &[a, b, c] : mesh.faces)
        text += ", <" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) + ">";
    return text + " }\n " + materialUse + "\n}\n";
}

} // namespace

PovRayScene povRayScene(const Scene &scene, int width, int height)
{
    PovRayScene pov;
    std::string &sdl = pov.sdl;
    sdl = "// " + scene.fileName + ", exported by raytrace (app/bench/PovRayExport.cpp) for POV-Ray 3.7.\n";
    sdl += "#version 3.7;\n";
    sdl += "global_settings {\n  assumed_gamma 1.0\n  max_trace_level " + std::to_string(scene.render.maxDepth + 1)
        + "\n  adc_bailout " + number(scene.render.minPower) + "\n  ambient_light rgb " + vector3(scene.ambient)
        + "\n}\n";
    sdl += "background { color rgb 0 }\n";
    sdl += camera(scene.camera, width, height);
    for (const Light &l : scene.lights)
        sdl += light(l);

    for (std::size_t i = 0; i < scene.textures.size(); ++i)
        pov.images.push_back({textureFile(static_cast<int>(i)), &scene.textures[i]});
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        sdl += material(scene.materials[i], static_cast<int>(i), TextureMapping::Planar);
        if (scene.materials[i].texture >= 0) {
            sdl += material(scene.materials[i], static_cast<int>(i), TextureMapping::Spherical);
            sdl += material(scene.materials[i], static_cast<int>(i), TextureMapping::Uv);
        }
    }
    auto use = [&](int index, TextureMapping mapping) {
        const bool textured = scene.materials[static_cast<std::size_t>(index)].texture >= 0;
        return " material { Material_" + std::to_string(index)
            + mappingSuffix(textured ? mapping : TextureMapping::Planar) + " }";
    };

    for (const Sphere &s : scene.spheres)
        sdl += "sphere { " + vector3(s.center) + ", " + number(s.radius) + use(s.material, TextureMapping::Spherical)
            + " }\n";
    for (const Plane &p : scene.planes) {
        const glm::dvec3 normal = glm::normalize(glm::cross(p.width, p.height));
        sdl += std::string(unitSquare) + use(p.material, TextureMapping::Planar) + "\n  "
            + matrix(p.width, p.height, normal, p.point) + "\n}\n";
    }
    for (const Box &b : scene.boxes) {
        sdl += "box { " + vector3(b.min) + ", " + vector3(b.max) + use(b.material, TextureMapping::Planar);
        // The box's own coordinates to the world: the images of x, y, z are linear's columns.
        if (b.transform)
            sdl += " "
                + matrix(
                    b.transform->linear[0], b.transform->linear[1], b.transform->linear[2], b.transform->translation);
        sdl += " }\n";
    }
    for (const Mesh &m : scene.meshes)
        sdl += mesh2(scene, m, use(m.material, TextureMapping::Uv));
    if (scene.skybox)
        sdl += skybox(scene, pov.images);
    return pov;
}

std::string writePovRayScene(const PovRayScene &pov, const std::string &dir, const std::string &name)
{
    const QDir folder(QString::fromStdString(dir));
    for (const PovRayScene::ImageFile &image : pov.images)
        writeImage(folder.filePath(QString::fromStdString(image.fileName)).toStdString(), *image.image);
    std::string path = folder.filePath(QString::fromStdString(name + ".pov")).toStdString();
    writeTextFile(path, pov.sdl);
    return path;
}

} // namespace rt
