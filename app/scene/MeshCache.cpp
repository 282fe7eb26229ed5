#include "scene/MeshCache.h"

#include <filesystem>
#include <mutex>
#include <system_error>

namespace rt {

namespace {

struct Entry {
    std::string key;
    TriangleList::Weak triangles;
    std::vector<Mesh> meshes;
};

// Scenes load on the window's background thread and on the main one.
std::mutex &cacheMutex()
{
    static std::mutex mutex;
    return mutex;
}
Entry &lastEntry()
{
    static Entry entry;
    return entry;
}

template<typename T> void appendBytes(std::string &key, const T &value)
{
    key.append(reinterpret_cast<const char *>(&value), sizeof value);
}

} // namespace

std::string MeshCache::keyOf(const std::vector<std::string> &files, const std::vector<Transform> &transforms)
{
    std::string key;
    for (std::size_t i = 0; i < files.size(); ++i) {
        std::error_code error;
        const std::filesystem::path path = std::filesystem::canonical(files[i], error);
        if (error || !std::filesystem::is_regular_file(path, error))
            return {};
        const auto size = std::filesystem::file_size(path, error);
        const auto modified = std::filesystem::last_write_time(path, error);
        if (error)
            return {};
        key += path.string();
        key += '\0';
        appendBytes(key, size);
        appendBytes(key, modified.time_since_epoch().count());
        appendBytes(key, transforms.at(i).linear);
        appendBytes(key, transforms.at(i).translation);
    }
    return key;
}

std::optional<CachedMeshes> MeshCache::find(const std::string &key)
{
    if (key.empty())
        return std::nullopt;
    const std::lock_guard<std::mutex> lock(cacheMutex());
    const Entry &entry = lastEntry();
    if (entry.key != key)
        return std::nullopt;
    CachedMeshes cached {entry.triangles.lock(), entry.meshes};
    if (cached.triangles.empty())
        return std::nullopt;
    return cached;
}

void MeshCache::keep(const std::string &key, const CachedMeshes &meshes)
{
    if (key.empty())
        return;
    const std::lock_guard<std::mutex> lock(cacheMutex());
    lastEntry() = {key, meshes.triangles.weak(), meshes.meshes};
}

} // namespace rt
