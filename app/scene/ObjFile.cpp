#include "scene/ObjFile.h"

#include "scene/Scene.h"

#include <tiny_obj_loader.h>

#include <sys/mman.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <memory>
#include <optional>
#include <streambuf>

namespace rt {

namespace {

// tinyobjloader's input: the text in memory, read in place. Where tinyobjloader stands in
// it tells which line a callback comes from (its callbacks carry no line numbers).
class TextBuffer : public std::streambuf {
public:
    explicit TextBuffer(std::string_view text)
    {
        // std::streambuf wants char *; tinyobjloader only ever reads through it.
        char *begin = const_cast<char *>(text.data());
        setg(begin, begin, begin + text.size());
    }
    const char *begin() const { return eback(); }
    const char *position() const { return gptr(); }
    const char *end() const { return egptr(); }
    // Makes tinyobjloader see the end of the file: it stops after the line it is on.
    void skipToEnd() { setg(eback(), egptr(), egptr()); }
};

// A file's words are separated by spaces and tabs, as tinyobjloader separates them.
bool isBlank(char c)
{
    return c == ' ' || c == '\t';
}
bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

// The words of a line after its keyword (v, vn, vt, f), one at a time, up to the end of
// the line or a '#' (a comment).
class Words {
public:
    explicit Words(std::string_view line)
        : m_rest(line)
    {
        skipBlanks();
        while (!m_rest.empty() && !isBlank(m_rest.front())) // the keyword
            m_rest.remove_prefix(1);
    }
    std::optional<std::string_view> next()
    {
        skipBlanks();
        if (m_rest.empty() || m_rest.front() == '#')
            return std::nullopt;
        std::size_t length = 0;
        while (length < m_rest.size() && !isBlank(m_rest[length]))
            ++length;
        const std::string_view word = m_rest.substr(0, length);
        m_rest.remove_prefix(length);
        return word;
    }

private:
    void skipBlanks()
    {
        while (!m_rest.empty() && isBlank(m_rest.front()))
            m_rest.remove_prefix(1);
    }
    std::string_view m_rest;
};

// The longest exponent tinyobjloader reads: it reads one past its int range as 0.
constexpr std::size_t maxExponentDigits = 9;

// Whether tinyobjloader reads all of word as the number it writes:
// [+-] (digits [. digits] | . digits) [(e|E) [+-] digits]. It would read "1x" as 1, "x"
// and "1e" as 0.
bool isNumber(std::string_view word)
{
    std::size_t i = 0;
    if (i < word.size() && (word[i] == '+' || word[i] == '-'))
        ++i;
    std::size_t mantissaDigits = 0;
    for (; i < word.size() && isDigit(word[i]); ++i)
        ++mantissaDigits;
    if (i < word.size() && word[i] == '.')
        for (++i; i < word.size() && isDigit(word[i]); ++i)
            ++mantissaDigits;
    if (mantissaDigits == 0)
        return false;
    if (i < word.size() && (word[i] == 'e' || word[i] == 'E')) {
        ++i;
        if (i < word.size() && (word[i] == '+' || word[i] == '-'))
            ++i;
        if (i == word.size())
            return false;
        while (i < word.size() && word[i] == '0')
            ++i;
        const std::size_t significant = i;
        for (; i < word.size() && isDigit(word[i]); ++i) { }
        if (i - significant > maxExponentDigits)
            return false;
    }
    return i == word.size();
}

// What an f line's corner word gives: v, v/t, v//n or v/t/n, each an integer.
struct CornerWord {
    bool hasUv = false;
    bool hasNormal = false;
};

// An index of at most 9 digits: more than a file within the mesh budget holds, and
// within the int that tinyobjloader reads it into.
bool isIndex(std::string_view word)
{
    std::size_t i = 0;
    if (i < word.size() && (word[i] == '+' || word[i] == '-'))
        ++i;
    const std::size_t digits = word.size() - i;
    return digits >= 1 && digits <= 9 && std::all_of(word.begin() + i, word.end(), isDigit);
}

std::optional<CornerWord> cornerWord(std::string_view word)
{
    const std::size_t firstSlash = word.find('/');
    if (firstSlash == std::string_view::npos)
        return isIndex(word) ? std::optional<CornerWord>(CornerWord {}) : std::nullopt;
    const std::string_view rest = word.substr(firstSlash + 1);
    const std::size_t secondSlash = rest.find('/');
    if (!isIndex(word.substr(0, firstSlash)))
        return std::nullopt;
    if (secondSlash == std::string_view::npos)
        return isIndex(rest) ? std::optional<CornerWord>(CornerWord {true, false}) : std::nullopt;
    const std::string_view uv = rest.substr(0, secondSlash);
    if (!(uv.empty() || isIndex(uv)) || !isIndex(rest.substr(secondSlash + 1)))
        return std::nullopt;
    return CornerWord {!uv.empty(), true};
}

std::string quotedWord(std::string_view word)
{
    constexpr std::size_t maxLength = 40;
    std::string out(word.substr(0, maxLength));
    std::replace_if(
        out.begin(), out.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }, '?');
    return "\"" + out + (word.size() > maxLength ? "...\"" : "\"");
}

// tinyobjloader's callbacks, checked against the line each comes from, into an ObjMesh.
class ObjReader {
public:
    ObjReader(std::string_view text, int triangleRoom)
        : m_buffer(text)
        , m_previousLineEnd(m_buffer.begin())
        , m_triangleRoom(triangleRoom)
    {
    }

    ObjMesh read(std::size_t textSize)
    {
        // A face line gives at most one triangle per two bytes ("f 1 2 3 4 5 ..."): reserved
        // (address space only, until used) so that a large file's triangles are not copied
        // as the array grows.
        m_mesh.triangles.reserve(std::min(static_cast<std::size_t>(m_triangleRoom), textSize / 2));
        tinyobj::callback_t callbacks;
        callbacks.vertex_cb = [](void *reader, double x, double y, double z, double) {
            static_cast<ObjReader *>(reader)->addPosition({x, y, z});
        };
        callbacks.normal_cb = [](void *reader, double x, double y, double z) {
            static_cast<ObjReader *>(reader)->addNormal({x, y, z});
        };
        callbacks.texcoord_cb = [](void *reader, double u, double v, double) {
            static_cast<ObjReader *>(reader)->addUv({u, v});
        };
        callbacks.index_cb = [](void *reader, tinyobj::index_t *indices, int count) {
            static_cast<ObjReader *>(reader)->addFace(indices, count);
        };
        std::istream stream(&m_buffer);
        // No MaterialReader: mtllib and usemtl are ignored, no .mtl file is opened.
        tinyobj::LoadObjWithCallback(stream, callbacks, this);
        if (m_failure)
            throw *m_failure;
        checkIndices();
        if (m_mesh.triangles.empty())
            throw ObjError(0, "has no faces (a mesh needs at least one triangle)");
        return std::move(m_mesh);
    }

private:
    // The line tinyobjloader has just read: it stands just past the line's end (\n, \r or
    // \r\n, as it splits lines). Its number is counted from the previous one's, so that
    // only the lines no callback came from (comments, groups) are counted apart.
    void findLine()
    {
        const char *begin = m_buffer.begin();
        const char *end = m_buffer.position();
        if (end > begin && end[-1] == '\n') {
            --end;
            if (end > begin && end[-1] == '\r')
                --end;
        } else if (end > begin && end[-1] == '\r') {
            --end;
        }
        // The last \n before the end (memrchr, many bytes at a time), then any lone \r after it,
        // which also ends a line; looked for only after the previous line, so that every byte
        // of the file is looked at about once.
        const void *newline = memrchr(m_previousLineEnd, '\n', static_cast<std::size_t>(end - m_previousLineEnd));
        const char *start = newline ? static_cast<const char *>(newline) + 1 : m_previousLineEnd;
        while (const void *cr = std::memchr(start, '\r', static_cast<std::size_t>(end - start)))
            start = static_cast<const char *>(cr) + 1;
        for (const char *p = m_previousLineEnd; p < start; ++p) {
            if (*p == '\n' || (*p == '\r' && (p + 1 == m_buffer.end() || p[1] != '\n')))
                ++m_lineNumber;
        }
        m_previousLineEnd = end;
        // tinyobjloader reads a line as a C string: it ends at a NUL byte.
        const void *nul = std::memchr(start, '\0', static_cast<std::size_t>(end - start));
        m_line
            = std::string_view(start, static_cast<std::size_t>((nul ? static_cast<const char *>(nul) : end) - start));
    }

    // Refuses the file at the current line; tinyobjloader stops after it.
    void fail(const std::string &problem)
    {
        m_failure = ObjError(m_lineNumber, problem);
        m_buffer.skipToEnd();
    }

    // The line's numbers, checked: minCount to maxCount of them (but not forbiddenCount),
    // each well formed, the first finiteCount of them (tinyobjloader's values) finite.
    bool checkNumbers(const char *what, int minCount, int maxCount, const char *forms, const glm::dvec3 &values,
        int finiteCount, int forbiddenCount = -1)
    {
        Words words(m_line);
        int count = 0;
        while (const auto word = words.next()) {
            if (!isNumber(*word)) {
                fail(quotedWord(*word) + " is not a number (in " + what + ")");
                return false;
            }
            if (count < finiteCount && !std::isfinite(values[count])) {
                fail("number " + quotedWord(*word) + " is not finite as a double (in " + what + ")");
                return false;
            }
            ++count;
        }
        if (count < minCount || count > maxCount || count == forbiddenCount) {
            fail(std::string(what) + " takes " + forms + ", got " + std::to_string(count) + " numbers");
            return false;
        }
        return true;
    }

    void addPosition(const glm::dvec3 &position)
    {
        if (m_failure)
            return;
        findLine();
        // x y z, then w (rational curves, ignored) or the common r g b colour extension.
        if (checkNumbers("a vertex (v)", 3, 6, "3 numbers (x y z), 4 (x y z w) or 6 (x y z r g b)", position, 3, 5))
            m_mesh.positions.push_back(position);
    }

    void addNormal(const glm::dvec3 &normal)
    {
        if (m_failure)
            return;
        findLine();
        if (!checkNumbers("a vertex normal (vn)", 3, 3, "3 numbers (x y z)", normal, 3))
            return;
        if (normal == glm::dvec3(0.0)) {
            fail("vertex normal 0 0 0 has no direction");
            return;
        }
        m_mesh.normals.push_back(normal);
    }

    void addUv(const glm::dvec2 &uv)
    {
        if (m_failure)
            return;
        findLine();
        if (checkNumbers("a texture coordinate (vt)", 1, 3, "1 to 3 numbers (u [v [w]])", glm::dvec3(uv, 0.0), 2))
            m_mesh.uvs.push_back(uv);
    }

    // A face's corner index: OBJ counts from 1, and a negative index back from the last
    // element read so far. Positive ones may point past the elements read so far (OBJ lets
    // a face come first); checkIndices checks them once the file is read.
    std::optional<int> resolve(int index, std::size_t readSoFar, const char *what, const char *plural)
    {
        if (index > 0) // the common case, inline: a million-triangle file has 9 million
            return index - 1;
        return resolveZeroOrNegative(index, readSoFar, what, plural);
    }

    std::optional<int> resolveZeroOrNegative(int index, std::size_t readSoFar, const char *what, const char *plural)
    {
        if (index == 0) {
            fail(std::string(what) + " index 0 (OBJ indices count from 1, negative ones back from the last)");
            return std::nullopt;
        }
        const long long resolved = static_cast<long long>(readSoFar) + index;
        if (resolved < 0) {
            fail(std::string(what) + " index " + std::to_string(index) + " out of range (the file has "
                + std::to_string(readSoFar) + " " + plural + " before this line)");
            return std::nullopt;
        }
        return static_cast<int>(resolved);
    }

    void addFace(const tinyobj::index_t *indices, int count)
    {
        if (m_failure)
            return;
        findLine();
        const std::size_t firstTriangle = m_mesh.triangles.size();
        Words words(m_line);
        bool everyCornerHasNormal = true, everyCornerHasUv = true;
        ObjCorner first, previous;
        // Each well-formed corner word is one of tinyobjloader's indices, in order.
        int corner = 0;
        for (; corner < count; ++corner) {
            const auto word = words.next();
            if (!word)
                break;
            const auto form = cornerWord(*word);
            if (!form) {
                fail(quotedWord(*word) + " is not a face corner (v, v/vt, v//vn or v/vt/vn, each an integer)");
                return;
            }
            const tinyobj::index_t &index = indices[corner];
            ObjCorner c;
            const auto position = resolve(index.vertex_index, m_mesh.positions.size(), "vertex", "vertices");
            if (!position)
                return;
            c.position = *position;
            if (form->hasUv) {
                const auto uv
                    = resolve(index.texcoord_index, m_mesh.uvs.size(), "texture coordinate", "texture coordinates");
                if (!uv)
                    return;
                c.uv = *uv;
            }
            if (form->hasNormal) {
                const auto normal
                    = resolve(index.normal_index, m_mesh.normals.size(), "vertex normal", "vertex normals");
                if (!normal)
                    return;
                c.normal = *normal;
            }
            everyCornerHasNormal &= form->hasNormal;
            everyCornerHasUv &= form->hasUv;
            // A fan from the first corner: (first, previous, this one).
            if (corner >= 2) {
                if (m_mesh.triangles.size() >= static_cast<std::size_t>(m_triangleRoom)) {
                    fail("the scene's meshes have more than " + std::to_string(limits::maxTriangles)
                        + " triangles together (the program's limit)");
                    return;
                }
                m_mesh.triangles.push_back({{first, previous, c}, m_lineNumber});
            }
            if (corner == 0)
                first = c;
            previous = c;
        }
        // Normals and texture coordinates only where the face gives them at every corner.
        for (std::size_t t = firstTriangle; t < m_mesh.triangles.size(); ++t) {
            for (ObjCorner &c : m_mesh.triangles[t].corners) {
                if (!everyCornerHasNormal)
                    c.normal = -1;
                if (!everyCornerHasUv)
                    c.uv = -1;
            }
        }
    }

    // Every index against what the whole file holds, in file order.
    void checkIndices() const
    {
        const auto outOfRange
            = [](int index, std::size_t size) { return index >= 0 && static_cast<std::size_t>(index) >= size; };
        const auto refuse = [](int index, std::size_t size, const char *what, const char *plural, int line) {
            throw ObjError(line,
                std::string(what) + " index " + std::to_string(index + 1) + " out of range (the file has "
                    + std::to_string(size) + " " + plural + ")");
        };
        const std::size_t positions = m_mesh.positions.size(), normals = m_mesh.normals.size(), uvs = m_mesh.uvs.size();
        for (const ObjTriangle &t : m_mesh.triangles) {
            for (const ObjCorner &c : t.corners) {
                if (outOfRange(c.position, positions))
                    refuse(c.position, positions, "vertex", "vertices", t.line);
                if (outOfRange(c.normal, normals))
                    refuse(c.normal, normals, "vertex normal", "vertex normals", t.line);
                if (outOfRange(c.uv, uvs))
                    refuse(c.uv, uvs, "texture coordinate", "texture coordinates", t.line);
            }
        }
    }

    TextBuffer m_buffer;
    const char *m_previousLineEnd;
    int m_lineNumber = 1;
    std::string_view m_line;
    int m_triangleRoom;
    ObjMesh m_mesh;
    std::optional<ObjError> m_failure;
};

// bytes of memory aligned to 2 MiB and marked for transparent huge pages, or null.
char *hugePageBuffer(std::size_t bytes)
{
    constexpr std::size_t hugePage = std::size_t(2) << 20;
    const std::size_t rounded = std::max(hugePage, (bytes + hugePage - 1) / hugePage * hugePage);
    auto *buffer = static_cast<char *>(std::aligned_alloc(hugePage, rounded));
    if (buffer)
        madvise(buffer, rounded, MADV_HUGEPAGE); // advice only: without it, 4 KiB pages
    return buffer;
}

} // namespace

ObjError::ObjError(int line, const std::string &problem)
    : std::runtime_error(problem)
    , m_line(line)
{
}

ObjMesh parseObj(std::string_view text, int triangleRoom)
{
    return ObjReader(text, triangleRoom).read(text.size());
}

ObjMesh readObjFile(const std::string &path, std::int64_t maxBytes, int triangleRoom)
{
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file)
        throw ObjError(0, "cannot open");
    const std::streamoff size = file.tellg();
    if (size < 0 || size > maxBytes)
        throw ObjError(0, "grew past the meshes' size limit after it was measured");
    // Not zero-filled first: a file of a hundred megabytes is read straight into it, in
    // huge pages where the kernel gives them (a 4 KiB page's fault is slow in a virtual
    // machine: docs/performance.md, "A million triangles").
    const std::unique_ptr<char, decltype(&std::free)> text(hugePageBuffer(static_cast<std::size_t>(size)), &std::free);
    if (!text)
        throw ObjError(0, "cannot read: out of memory");
    file.seekg(0);
    file.read(text.get(), static_cast<std::streamsize>(size));
    if (file.bad())
        throw ObjError(0, "cannot read");
    // A file that shrank since: what is there.
    return parseObj(std::string_view(text.get(), static_cast<std::size_t>(file.gcount())), triangleRoom);
}

} // namespace rt
