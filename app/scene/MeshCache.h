// The meshes of the last scene loaded, for the next load of a scene with the same meshes:
// a reload that edited a light or a material does not read and check a 110 MB OBJ file
// again, and gets the very same triangles (TriangleList::sharesDataWith), so that the
// renderer keeps the bounding hierarchy and the buffers it made of them.
//
// "The same meshes": the same files (canonical path, size and modification time, to the
// nanosecond the file system keeps) with the same transforms, in the same order. A file
// saved again changes its time, so it is read again. The cache holds the triangles
// weakly: once no Scene holds them any more, they are freed, and the next load reads
// the files.
#pragma once

#include "scene/Scene.h"

#include <optional>
#include <string>
#include <vector>

namespace rt {

struct CachedMeshes {
    TriangleList triangles;
    std::vector<Mesh> meshes; // their firstTriangle and triangleCount
};

class MeshCache {
public:
    // A key for the files and transforms of a scene's meshes; empty where some file
    // cannot be stamped (missing, not a regular file): such a load is not cached.
    static std::string keyOf(const std::vector<std::string> &files, const std::vector<Transform> &transforms);

    // What the last load with this key made, while some Scene still holds its triangles.
    static std::optional<CachedMeshes> find(const std::string &key);
    static void keep(const std::string &key, const CachedMeshes &meshes);
};

} // namespace rt
