#include "meshgen/ObjWriter.h"

#include <fstream>
#include <stdexcept>

namespace rt {

namespace {

void appendNumbers(std::string &text, const char *keyword, std::initializer_list<double> values)
{
    text += keyword;
    for (const double value : values)
        text += ' ' + meshNumberText(value);
    text += '\n';
}

} // namespace

std::string objText(const GeneratedMesh &mesh)
{
    std::string text = "# " + mesh.description + "\n# made by tools/mesh_generator (app/meshgen)\n";
    text += "# " + std::to_string(mesh.positions.size()) + " positions, " + std::to_string(mesh.uvs.size())
        + " texture coordinates, " + std::to_string(mesh.normals.size()) + " normals, "
        + std::to_string(mesh.faces.size()) + " triangles\n";
    for (const glm::dvec3 &p : mesh.positions)
        appendNumbers(text, "v", {p.x, p.y, p.z});
    for (const glm::dvec2 &uv : mesh.uvs)
        appendNumbers(text, "vt", {uv.x, uv.y});
    for (const glm::dvec3 &n : mesh.normals)
        appendNumbers(text, "vn", {n.x, n.y, n.z});
    for (const auto &face : mesh.faces) {
        text += 'f';
        for (const MeshCorner &c : face) {
            text += ' ' + std::to_string(c.position + 1) + '/';
            if (c.uv >= 0)
                text += std::to_string(c.uv + 1);
            text += '/' + std::to_string(c.normal + 1);
        }
        text += '\n';
    }
    return text;
}

void writeObjFile(const GeneratedMesh &mesh, const std::string &path)
{
    std::ofstream file(path, std::ios::binary);
    const std::string text = objText(mesh);
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.close();
    if (!file)
        throw std::runtime_error("cannot write " + path);
}

} // namespace rt
