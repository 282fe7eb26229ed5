#include "scene/SceneLoader.h"

#include "image/ImageFile.h"
#include "scene/MeshCache.h"
#include "scene/ObjFile.h"
#include "scene/RenderSettingRanges.h"
#include "skybox/SkyboxLoader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <map>
#include <optional>
#include <set>
#include <utility>
#include <vector>

namespace rt {

namespace {

std::string formatMessage(
    const std::string &file, const std::string &jsonPath, const std::string &problem, int line, int column)
{
    if (line > 0)
        return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + problem;
    if (jsonPath.empty())
        return file + ": " + problem;
    return file + ": " + jsonPath + ": " + problem;
}

// The shortest text that reads back as the same double, so a message quotes the file's number.
std::string formatNumber(double value)
{
    // Whole numbers as integers: "1000000", not "1e+06".
    if (value == std::floor(value) && std::abs(value) < 1e15)
        return std::to_string(static_cast<long long>(value));
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

// A key or string from the file as it may appear in a one-line message: control
// characters become '?', and a hostile kilobyte-long key is cut short.
std::string printable(const QString &text)
{
    constexpr int maxLength = 40;
    std::string out = text.left(maxLength).toStdString();
    std::replace_if(
        out.begin(), out.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }, '?');
    if (text.size() > maxLength)
        out += "...";
    return out;
}

std::string quoted(const QString &text)
{
    return "\"" + printable(text) + "\"";
}

// JSON paths in the contract's form: materials.glass.eta, lights[0].color[1].
std::string memberPath(const std::string &parent, const QString &key)
{
    return parent.empty() ? printable(key) : parent + "." + printable(key);
}

std::string elementPath(const std::string &parent, int index)
{
    return parent + "[" + std::to_string(index) + "]";
}

std::string describe(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null:
        return "null";
    case QJsonValue::Bool:
        return value.toBool() ? "true" : "false";
    case QJsonValue::Double:
        return formatNumber(value.toDouble());
    case QJsonValue::String:
        return "the string " + quoted(value.toString());
    case QJsonValue::Array:
        return "an array";
    case QJsonValue::Object:
        return "an object";
    case QJsonValue::Undefined:
        break;
    }
    return "nothing";
}

// v / |v|, scaled first so that large finite components do not overflow; nullopt for zero.
std::optional<glm::dvec3> direction(const glm::dvec3 &v)
{
    const double scale = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (scale == 0.0)
        return std::nullopt;
    return glm::normalize(v / scale);
}

bool isJsonSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isJsonDelimiter(char c)
{
    return isJsonSpace(c) || (c != '\0' && std::strchr(",:[]{}", c));
}

// The word (number or literal) that starts at offset, up to the next delimiter.
std::string wordAt(const QByteArray &json, int offset)
{
    int end = offset;
    while (end < json.size() && !isJsonDelimiter(json[end]))
        ++end;
    return json.mid(offset, end - offset).toStdString();
}

// Where a syntax error is, from QJsonParseError::offset (a byte offset into the UTF-8
// text). Qt's offset usually lies just past the character that broke the grammar (in an
// array also past the spaces after it); for a bad literal or number it lies somewhere in
// or after the word, and for text after the document it lies on that text. Returns the
// 0-based byte offset of the character to blame.
int blamedOffset(const QByteArray &json, const QJsonParseError &error)
{
    const int size = json.size();
    const int offset = std::clamp<int>(error.offset, 0, size);
    if (offset >= size) {
        // The file ended too early: blame the place just after its last token.
        int end = size;
        while (end > 0 && isJsonSpace(json[end - 1]))
            --end;
        return end;
    }
    if (error.error == QJsonParseError::GarbageAtEnd)
        return offset;
    if (error.error == QJsonParseError::IllegalValue || error.error == QJsonParseError::IllegalNumber) {
        int start = offset;
        // Qt may have read the delimiter after a short literal ("nul,"): step back over it.
        if (start > 0 && !isJsonSpace(json[start - 1]) && isJsonDelimiter(json[start - 1]))
            --start;
        while (start > 0 && !isJsonDelimiter(json[start - 1]))
            --start;
        return start;
    }
    // Past the unexpected character, and in arrays past the spaces after it too.
    int end = offset;
    while (end > 0 && isJsonSpace(json[end - 1]))
        --end;
    return std::max(end - 1, 0);
}

// 1-based line and column (in characters, not bytes) of a byte offset.
std::pair<int, int> lineAndColumn(const QByteArray &json, int offset)
{
    int line = 1, column = 1;
    for (int i = 0; i < offset && i < json.size(); ++i) {
        const auto c = static_cast<unsigned char>(json[i]);
        if (c == '\n') {
            ++line;
            column = 1;
        } else if ((c & 0xC0) != 0x80) { // not a UTF-8 continuation byte
            ++column;
        }
    }
    return {line, column};
}

// Qt's error names the grammar rule ("unterminated object"); say what a person typed instead.
std::string syntaxProblem(const QByteArray &json, const QJsonParseError &error, int blamed)
{
    const bool atEnd = error.offset >= json.size();
    const char found = blamed < json.size() ? json[blamed] : '\0';
    if (!atEnd && found == '/')
        return "comments are not allowed in JSON";
    if (!atEnd && found == '\'')
        return "JSON strings and keys take double quotes, not single quotes";
    switch (error.error) {
    case QJsonParseError::UnterminatedObject:
        return atEnd ? "the file ends inside an object" : "missing ',' or '}' after an object member";
    case QJsonParseError::MissingNameSeparator:
        return atEnd ? "the file ends after a key" : "missing ':' after a key";
    case QJsonParseError::UnterminatedArray:
        return atEnd ? "the file ends inside an array" : "missing ',' or ']' after an array element";
    case QJsonParseError::MissingValueSeparator:
        return "missing ',' between array elements";
    case QJsonParseError::IllegalValue:
        return atEnd ? "the file ends where a value was expected"
                     : "not a JSON value: " + printable(QString::fromStdString(wordAt(json, blamed)))
                + " (expected an object, array, string, number, true, false or null)";
    case QJsonParseError::TerminationByNumber:
        return "the file ends after a number";
    case QJsonParseError::IllegalNumber: {
        const std::string word = wordAt(json, blamed);
        const QString bare = QString::fromStdString(word).remove(QLatin1Char('-')).remove(QLatin1Char('+')).toLower();
        if (bare == QLatin1String("nan") || bare == QLatin1String("infinity") || bare == QLatin1String("inf"))
            return "NaN and Infinity are not JSON numbers (every number must be finite)";
        if (!word.empty() && !std::isfinite(std::strtod(word.c_str(), nullptr)))
            return "number " + printable(QString::fromStdString(word)) + " is too large (not finite as a double)";
        return "invalid number " + printable(QString::fromStdString(word));
    }
    case QJsonParseError::IllegalEscapeSequence:
        return "invalid escape sequence in a string";
    case QJsonParseError::IllegalUTF8String:
        return "invalid UTF-8 in a string";
    case QJsonParseError::UnterminatedString:
        return "unterminated string";
    case QJsonParseError::MissingObject:
        return "a ',' must be followed by another member (trailing commas are not JSON)";
    case QJsonParseError::DeepNesting:
        return "nested deeper than " + std::to_string(limits::maxJsonNesting) + " levels (the program's limit)";
    case QJsonParseError::DocumentTooLarge:
        return "document too large";
    case QJsonParseError::GarbageAtEnd:
        return "unexpected text after the end of the document";
    case QJsonParseError::NoError:
        break;
    }
    return error.errorString().toStdString();
}

// Qt's parser keeps the last of two equal keys and nests as deep as 1024 levels. This
// pass over text Qt has accepted finds what the scene format refuses instead: a
// duplicate key (the first value would be silently dropped) outside "extra" objects,
// and a value nested deeper than limits::maxJsonNesting, in document order.
// Returns the JSON path and problem of the first one found.
std::optional<std::pair<std::string, std::string>> findStructureProblem(const QByteArray &json)
{
    struct Container {
        bool isObject = false;
        bool insideExtra = false; // an "extra" object or inside one: kept for tools, not checked
        std::string path;
        int index = 0; // arrays: the current element
        bool expectKey = true; // objects: the next string is a key
        QString key; // objects: the current member's key
        std::set<QString> keys;
    };
    std::vector<Container> stack;
    const auto valuePath = [&stack]() {
        if (stack.empty())
            return std::string();
        const Container &c = stack.back();
        return c.isObject ? memberPath(c.path, c.key) : elementPath(c.path, c.index);
    };

    for (int i = 0; i < json.size(); ++i) {
        switch (json[i]) {
        case '{':
        case '[': {
            Container c;
            c.isObject = json[i] == '{';
            c.path = valuePath();
            c.insideExtra = !stack.empty()
                && (stack.back().insideExtra || (stack.back().isObject && stack.back().key == QLatin1String("extra")));
            if (stack.size() >= static_cast<std::size_t>(limits::maxJsonNesting))
                return std::make_pair(c.path,
                    "nested deeper than " + std::to_string(limits::maxJsonNesting) + " levels (the program's limit)");
            stack.push_back(std::move(c));
            break;
        }
        case '}':
        case ']':
            stack.pop_back();
            break;
        case ',':
            if (stack.back().isObject)
                stack.back().expectKey = true;
            else
                ++stack.back().index;
            break;
        case '"': {
            const int start = i;
            bool escaped = false;
            for (++i; i < json.size() && (escaped || json[i] != '"'); ++i)
                escaped = !escaped && json[i] == '\\';
            Container &c = stack.back();
            if (c.isObject && c.expectKey) {
                const QByteArray token = json.mid(start, i - start + 1);
                // Let Qt decode escapes, so "r\u0061dius" and "radius" are one key.
                c.key = token.contains('\\') ? QJsonDocument::fromJson("[" + token + "]").array().first().toString()
                                             : QString::fromUtf8(token.mid(1, token.size() - 2));
                c.expectKey = false;
                if (!c.insideExtra && !c.keys.insert(c.key).second)
                    return std::make_pair(memberPath(c.path, c.key),
                        std::string("duplicate key (the scene format does not say which one counts)"));
            }
            break;
        }
        default:
            break; // whitespace, ':', numbers and literals carry no structure
        }
    }
    return std::nullopt;
}

// The sine and cosine of an angle in degrees, exact at multiples of 90 degrees (a box turned
// by 90 degrees stays exactly axis-aligned): the angle is reduced to its nearest quarter turn
// and a rest within 45 degrees of it, and only the rest goes through sin and cos.
std::pair<double, double> sinCosDegrees(double degrees)
{
    constexpr double radiansPerDegree = 3.14159265358979323846 / 180.0;
    const double turn = std::remainder(degrees, 360.0); // in [-180, 180], exactly
    const double quarters = std::nearbyint(turn / 90.0);
    const double rest = (turn - 90.0 * quarters) * radiansPerDegree;
    const double s = std::sin(rest), c = std::cos(rest);
    switch (static_cast<int>(quarters) & 3) {
    case 0:
        return {s, c};
    case 1: // rest + 90 degrees
        return {c, -s};
    case 2: // rest + 180 degrees
        return {-s, -c};
    default: // rest - 90 degrees
        return {-c, s};
    }
}

// Rotations counter-clockwise looking down an axis towards the origin (glm's matrices are
// built column by column).
glm::dmat3 rotationX(double degrees)
{
    const auto [s, c] = sinCosDegrees(degrees);
    return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, c, s), glm::dvec3(0, -s, c));
}
glm::dmat3 rotationY(double degrees)
{
    const auto [s, c] = sinCosDegrees(degrees);
    return glm::dmat3(glm::dvec3(c, 0, -s), glm::dvec3(0, 1, 0), glm::dvec3(s, 0, c));
}
glm::dmat3 rotationZ(double degrees)
{
    const auto [s, c] = sinCosDegrees(degrees);
    return glm::dmat3(glm::dvec3(c, s, 0), glm::dvec3(-s, c, 0), glm::dvec3(0, 0, 1));
}

bool isFinite(const glm::dvec3 &v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The smallest |det| a transform's 3x3 part may have, relative to the product of its
// columns' lengths (scene format, "Transforms"): below it the map all but flattens the
// object to a plane or a line.
constexpr double minRelativeDeterminant = 1e-12;

// A bouncing ball's largest restitution below 1 (see readBounce).
constexpr double maxDampedRestitution = 0.999;
// The window's keys 1 to 9 choose among a sphere's key_materials.
constexpr int maxKeyMaterials = 9;

// What all of a scene's images share (docs/image-loading.md).
ImageBudgetLimits imageBudgetLimits()
{
    return {limits::maxImageSide, limits::maxSceneTexels, limits::maxSceneImageFileBytes,
        std::chrono::milliseconds(limits::maxImageLoadMilliseconds)};
}

// Reads one validated Scene; every check throws a SceneError on the first problem.
// Cheap checks of the whole document come first, images are read last.
class SceneReader {
public:
    SceneReader(std::string fileName, std::string baseDir)
        : m_file(std::move(fileName))
        , m_baseDir(std::move(baseDir))
        , m_imageBudget(imageBudgetLimits())
    {
    }

    Scene read(const QByteArray &json);
    // A kept view (docs/cli.md, --camera): an object with the scene format's "camera",
    // and what the window wrote beside it ("version", "render", "size", "scene"), unread.
    Camera readView(const QByteArray &json);
    // The "skybox" key's value: a folder next to the scene, else a bundled skybox.
    CubeMap loadSkybox(const QString &name);

private:
    // A material's texture, read once every cheap check has passed.
    struct PendingTexture {
        int material;
        QString file;
        std::string path;
    };
    // A mesh whose keys have been read; its OBJ file is read once every cheap check has passed.
    struct PendingMesh {
        Mesh mesh;
        QString file;
        std::string path; // meshes[i]
        bool hasTransform = false;
    };

    [[noreturn]] void fail(const std::string &path, const std::string &problem) const
    {
        throw SceneError(m_file, path, problem);
    }

    QJsonObject parseDocument(const QByteArray &json) const;
    void checkKeys(const QJsonObject &object, const std::string &path, std::initializer_list<const char *> known) const;
    QJsonValue required(const QJsonObject &object, const char *key, const std::string &path) const;
    QJsonObject object(const QJsonValue &value, const std::string &path) const;
    QJsonArray list(const QJsonObject &parent, const char *key, int limit, const char *what) const;
    double number(const QJsonValue &value, const std::string &path) const;
    int integer(const QJsonValue &value, const std::string &path, int min, int limit) const;
    glm::dvec3 vector3(const QJsonValue &value, const std::string &path) const;
    glm::dvec3 color(const QJsonValue &value, const std::string &path) const;
    QString text(const QJsonValue &value, const std::string &path) const;

    void readVersion(const QJsonObject &root) const;
    Camera readCamera(const QJsonValue &value, const std::string &path) const;
    Light readLight(const QJsonValue &value, const std::string &path) const;
    Material readMaterial(const QString &name, const QJsonValue &value, const std::string &path);
    int materialIndex(const QJsonObject &object, const std::string &path) const;
    int materialNamed(const QString &name, const std::string &materialPath) const;
    // A sphere, and its motion and key materials where it has them.
    Sphere readSphere(const QJsonValue &value, const std::string &path, std::optional<Bounce> &bounce,
        std::vector<int> &keyMaterials) const;
    Bounce readBounce(const QJsonValue &value, const std::string &path, const Sphere &sphere) const;
    std::vector<int> readKeyMaterials(const QJsonValue &value, const std::string &path) const;
    Plane readPlane(const QJsonValue &value, const std::string &path) const;
    Box readBox(const QJsonValue &value, const std::string &path) const;
    Transform readTransform(const QJsonValue &value, const std::string &path) const;
    glm::dvec3 readScale(const QJsonValue &value, const std::string &path) const;
    Transform readMatrix(const QJsonValue &value, const std::string &path) const;
    void checkInvertible(const Transform &transform, const std::string &path) const;
    void readMesh(const QJsonValue &value, const std::string &path);
    RenderSettings readRender(const QJsonValue &value, const std::string &path) const;
    void checkExtra(const QJsonValue &value, const std::string &path) const;
    std::optional<QString> readSkyboxName(const QJsonObject &root) const;
    std::vector<Image> loadTextures(std::vector<Material> &materials);
    void loadMeshes(Scene &scene);
    void appendTriangles(
        TriangleList::Data &triangles, const ObjMesh &obj, const PendingMesh &pending, int meshIndex) const;

    std::string m_file;
    std::string m_baseDir;
    // Shared by every texture and skybox face of the scene, timed from the start of the load.
    ImageBudget m_imageBudget;
    std::map<QString, int> m_materialIndex;
    std::vector<QString> m_materialNames;
    std::vector<PendingTexture> m_textures;
    std::vector<PendingMesh> m_meshes;
};

QJsonObject SceneReader::parseDocument(const QByteArray &json) const
{
    if (json.size() > limits::maxSceneFileBytes)
        fail("",
            "is " + std::to_string(json.size()) + " bytes, more than the limit of "
                + std::to_string(limits::maxSceneFileBytes) + " bytes");
    if (json.trimmed().isEmpty())
        throw SceneError(m_file, "", "JSON syntax error: the file is empty (a scene is a JSON object)", 1, 1);
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(json, &error);
    if (error.error != QJsonParseError::NoError) {
        const int blamed = blamedOffset(json, error);
        const auto [line, column] = lineAndColumn(json, blamed);
        throw SceneError(m_file, "", "JSON syntax error: " + syntaxProblem(json, error, blamed), line, column);
    }
    if (!document.isObject())
        fail("", "the top level must be a JSON object, got an array");
    if (const auto problem = findStructureProblem(json))
        fail(problem->first, problem->second);
    return document.object();
}

void SceneReader::checkKeys(
    const QJsonObject &object, const std::string &path, std::initializer_list<const char *> known) const
{
    for (auto it = object.begin(); it != object.end(); ++it) {
        const QString &key = it.key();
        if (key == QLatin1String("extra")) {
            checkExtra(it.value(), memberPath(path, key));
            continue;
        }
        if (std::none_of(known.begin(), known.end(), [&key](const char *k) { return key == QLatin1String(k); })) {
            std::string names;
            for (const char *k : known)
                names += (names.empty() ? "" : ", ") + std::string(k);
            fail(memberPath(path, key), "unknown key (known here: " + names + ", extra)");
        }
    }
}

// "extra" is kept for tools and its contents are never checked, but it must be an object.
void SceneReader::checkExtra(const QJsonValue &value, const std::string &path) const
{
    if (!value.isObject())
        fail(path, "must be an object (kept for tools), got " + describe(value));
}

QJsonValue SceneReader::required(const QJsonObject &object, const char *key, const std::string &path) const
{
    const auto it = object.find(QLatin1String(key));
    if (it == object.end())
        fail(memberPath(path, QLatin1String(key)), "required key is missing");
    return it.value();
}

QJsonObject SceneReader::object(const QJsonValue &value, const std::string &path) const
{
    if (!value.isObject())
        fail(path, "must be an object, got " + describe(value));
    return value.toObject();
}

QJsonArray SceneReader::list(const QJsonObject &parent, const char *key, int limit, const char *what) const
{
    const QJsonValue value = parent.value(QLatin1String(key));
    if (value.isUndefined())
        return {};
    if (!value.isArray())
        fail(key, "must be an array, got " + describe(value));
    QJsonArray array = value.toArray();
    if (array.size() > limit)
        fail(key,
            "has " + std::to_string(array.size()) + " " + what + ", more than the limit of " + std::to_string(limit));
    return array;
}

double SceneReader::number(const QJsonValue &value, const std::string &path) const
{
    if (!value.isDouble())
        fail(path, "must be a number, got " + describe(value));
    const double v = value.toDouble();
    if (!std::isfinite(v))
        fail(path, "must be a finite number, got " + formatNumber(v));
    return v;
}

int SceneReader::integer(const QJsonValue &value, const std::string &path, int min, int limit) const
{
    const double v = number(value, path);
    if (v != std::floor(v))
        fail(path, "must be an integer, got " + formatNumber(v));
    if (v < min)
        fail(path, "must be >= " + std::to_string(min) + ", got " + formatNumber(v));
    if (v > limit)
        fail(path, "must be <= " + std::to_string(limit) + " (the program's limit), got " + formatNumber(v));
    return static_cast<int>(v);
}

glm::dvec3 SceneReader::vector3(const QJsonValue &value, const std::string &path) const
{
    if (!value.isArray() || value.toArray().size() != 3) {
        const std::string got
            = value.isArray() ? "an array of " + std::to_string(value.toArray().size()) + " elements" : describe(value);
        fail(path, "must be an array of 3 numbers, got " + got);
    }
    const QJsonArray array = value.toArray();
    return {number(array[0], elementPath(path, 0)), number(array[1], elementPath(path, 1)),
        number(array[2], elementPath(path, 2))};
}

glm::dvec3 SceneReader::color(const QJsonValue &value, const std::string &path) const
{
    const glm::dvec3 c = vector3(value, path);
    for (int i = 0; i < 3; ++i) {
        if (c[i] < 0.0)
            fail(elementPath(path, i), "a colour component must be >= 0, got " + formatNumber(c[i]));
    }
    return c;
}

QString SceneReader::text(const QJsonValue &value, const std::string &path) const
{
    if (!value.isString())
        fail(path, "must be a string, got " + describe(value));
    return value.toString();
}

void SceneReader::readVersion(const QJsonObject &root) const
{
    // Checked before anything else: a file of another version may have keys this one lacks.
    const QJsonValue value = required(root, "version", "");
    const double v = number(value, "version");
    if (v != 1.0)
        fail("version", "must be 1 (the only version this program reads), got " + formatNumber(v));
}

Camera SceneReader::readCamera(const QJsonValue &value, const std::string &path) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"position", "target", "up", "fov_y"});
    Camera camera;
    camera.position = vector3(required(o, "position", path), memberPath(path, "position"));
    camera.target = vector3(required(o, "target", path), memberPath(path, "target"));
    camera.up = vector3(required(o, "up", path), memberPath(path, "up"));
    camera.fovYDegrees = number(required(o, "fov_y", path), memberPath(path, "fov_y"));
    if (!(camera.fovYDegrees > 0.0 && camera.fovYDegrees < 180.0))
        fail(memberPath(path, "fov_y"),
            "must be > 0 and < 180 (degrees, the full vertical field of view), got "
                + formatNumber(camera.fovYDegrees));
    const glm::dvec3 view = camera.target - camera.position;
    if (!std::isfinite(view.x) || !std::isfinite(view.y) || !std::isfinite(view.z))
        fail(memberPath(path, "target"), "is too far from camera.position (the distance overflows)");
    const auto forward = direction(view);
    if (!forward)
        fail(memberPath(path, "target"), "must differ from camera.position");
    const auto up = direction(camera.up);
    if (!up)
        fail(memberPath(path, "up"), "must not be the zero vector");
    // A sine below 1e-6 (0.00006 degrees) leaves the camera's right vector to rounding.
    if (glm::length(glm::cross(*forward, *up)) < 1e-6)
        fail(memberPath(path, "up"), "is parallel to the view direction (target - position)");
    return camera;
}

Light SceneReader::readLight(const QJsonValue &value, const std::string &path) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"position", "color", "radius", "samples"});
    Light light;
    light.position = vector3(required(o, "position", path), memberPath(path, "position"));
    if (o.contains("color"))
        light.color = color(o.value("color"), memberPath(path, "color"));
    if (o.contains("radius")) {
        light.radius = number(o.value("radius"), memberPath(path, "radius"));
        if (light.radius < 0.0)
            fail(memberPath(path, "radius"), "must be >= 0, got " + formatNumber(light.radius));
    }
    if (o.contains("samples"))
        light.samples = integer(o.value("samples"), memberPath(path, "samples"), renderRange::lightSamples.min,
            renderRange::lightSamples.max);
    return light;
}

Material SceneReader::readMaterial(const QString &name, const QJsonValue &value, const std::string &path)
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"phong_factor", "eta", "ambient", "diffuse", "specular", "shininess", "texture"});
    Material m;
    m.name = name.toStdString();
    m.phongFactor = number(required(o, "phong_factor", path), memberPath(path, "phong_factor"));
    if (m.phongFactor < 0.0 || m.phongFactor > 1.0)
        fail(memberPath(path, "phong_factor"), "must be in [0, 1], got " + formatNumber(m.phongFactor));
    m.eta = number(required(o, "eta", path), memberPath(path, "eta"));
    if (m.eta < 0.0)
        fail(memberPath(path, "eta"), "must be >= 0 (0: mirror, > 0: dielectric), got " + formatNumber(m.eta));
    if (o.contains("ambient"))
        m.ambient = color(o.value("ambient"), memberPath(path, "ambient"));
    if (o.contains("diffuse"))
        m.diffuse = color(o.value("diffuse"), memberPath(path, "diffuse"));
    if (o.contains("specular"))
        m.specular = color(o.value("specular"), memberPath(path, "specular"));
    if (o.contains("shininess")) {
        m.shininess = number(o.value("shininess"), memberPath(path, "shininess"));
        if (m.shininess < 0.0)
            fail(memberPath(path, "shininess"), "must be >= 0, got " + formatNumber(m.shininess));
    }
    if (o.contains("texture")) {
        const std::string texturePath = memberPath(path, "texture");
        const QString file = text(o.value("texture"), texturePath);
        if (file.isEmpty())
            fail(texturePath, "must name an image file, got an empty string");
        // This material's index: the materials read so far.
        m_textures.push_back({static_cast<int>(m_materialNames.size()), file, texturePath});
    }
    return m;
}

int SceneReader::materialIndex(const QJsonObject &object, const std::string &path) const
{
    const std::string materialPath = memberPath(path, "material");
    return materialNamed(text(required(object, "material", path), materialPath), materialPath);
}

int SceneReader::materialNamed(const QString &name, const std::string &materialPath) const
{
    const auto it = m_materialIndex.find(name);
    if (it == m_materialIndex.end()) {
        std::string known;
        constexpr std::size_t shown = 8;
        for (std::size_t i = 0; i < m_materialNames.size() && i < shown; ++i)
            known += (i ? ", " : "") + printable(m_materialNames[i]);
        if (m_materialNames.size() > shown)
            known += ", ...";
        fail(materialPath, "unknown material " + quoted(name) + " (materials: " + known + ")");
    }
    return it->second;
}

Sphere SceneReader::readSphere(const QJsonValue &value, const std::string &path, std::optional<Bounce> &bounce,
    std::vector<int> &keyMaterials) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"center", "radius", "material", "bounce", "key_materials"});
    Sphere s;
    s.center = vector3(required(o, "center", path), memberPath(path, "center"));
    s.radius = number(required(o, "radius", path), memberPath(path, "radius"));
    if (s.radius <= 0.0)
        fail(memberPath(path, "radius"), "must be > 0, got " + formatNumber(s.radius));
    if (o.contains("bounce"))
        bounce = readBounce(o.value("bounce"), memberPath(path, "bounce"), s);
    s.material = materialIndex(o, path);
    if (o.contains("key_materials"))
        keyMaterials = readKeyMaterials(o.value("key_materials"), memberPath(path, "key_materials"));
    return s;
}

Bounce SceneReader::readBounce(const QJsonValue &value, const std::string &path, const Sphere &sphere) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"velocity", "restitution", "gravity", "floor"});
    Bounce b;
    if (o.contains("velocity"))
        b.velocity = number(o.value("velocity"), memberPath(path, "velocity"));
    if (o.contains("restitution")) {
        b.restitution = number(o.value("restitution"), memberPath(path, "restitution"));
        // Below 1 the ball comes to rest after about ln(1e-6 / speed) / ln(restitution)
        // bounces, which motion/BallPhysics steps through one by one: 0.999 keeps that
        // under 4e5 for any finite speed; 1 skips whole flights in one step.
        if (!((b.restitution >= 0.0 && b.restitution <= maxDampedRestitution) || b.restitution == 1.0))
            fail(memberPath(path, "restitution"),
                "must be in [0, " + formatNumber(maxDampedRestitution) + "] or 1 (bounces forever), got "
                    + formatNumber(b.restitution));
    }
    if (o.contains("gravity")) {
        b.gravity = number(o.value("gravity"), memberPath(path, "gravity"));
        if (!(b.gravity > 0.0))
            fail(memberPath(path, "gravity"), "must be > 0 (downward), got " + formatNumber(b.gravity));
    }
    if (o.contains("floor"))
        b.floor = number(o.value("floor"), memberPath(path, "floor"));
    // The same expression motion/SceneAtTime hands the physics as the start height.
    const double height = sphere.center.y - b.floor;
    if (!(height >= sphere.radius))
        fail(memberPath(path, "floor"),
            "the ball must start on or above its floor: center[1] - radius = "
                + formatNumber(sphere.center.y - sphere.radius) + ", got floor " + formatNumber(b.floor));
    const double impactSpeedSquared = b.velocity * b.velocity + 2.0 * b.gravity * (height - sphere.radius);
    if (!std::isfinite(impactSpeedSquared))
        fail(path, "the ball's speed at the floor overflows a double (velocity, gravity or height too large)");
    return b;
}

std::vector<int> SceneReader::readKeyMaterials(const QJsonValue &value, const std::string &path) const
{
    if (!value.isArray())
        fail(path, "must be an array of material names, got " + describe(value));
    const QJsonArray names = value.toArray();
    if (names.isEmpty() || names.size() > maxKeyMaterials)
        fail(path,
            "must name 1 to " + std::to_string(maxKeyMaterials) + " materials (keys 1 to "
                + std::to_string(maxKeyMaterials) + "), got " + std::to_string(names.size()));
    std::vector<int> materials;
    for (int i = 0; i < names.size(); ++i) {
        const std::string elementAt = elementPath(path, i);
        materials.push_back(materialNamed(text(names[i], elementAt), elementAt));
    }
    return materials;
}

Plane SceneReader::readPlane(const QJsonValue &value, const std::string &path) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"point", "width", "height", "material"});
    Plane p;
    p.point = vector3(required(o, "point", path), memberPath(path, "point"));
    p.width = vector3(required(o, "width", path), memberPath(path, "width"));
    p.height = vector3(required(o, "height", path), memberPath(path, "height"));
    const double area = glm::length(glm::cross(p.width, p.height));
    if (!(area > 0.0) || !std::isfinite(area))
        fail(memberPath(path, "height"),
            "|width x height| must be > 0 and finite (a plane needs an area), got " + formatNumber(area));
    p.material = materialIndex(o, path);
    return p;
}

Box SceneReader::readBox(const QJsonValue &value, const std::string &path) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"min", "max", "material", "transform"});
    Box b;
    b.min = vector3(required(o, "min", path), memberPath(path, "min"));
    b.max = vector3(required(o, "max", path), memberPath(path, "max"));
    for (int axis = 0; axis < 3; ++axis) {
        if (!(b.min[axis] < b.max[axis]))
            fail(elementPath(memberPath(path, "max"), axis),
                "must be > min[" + std::to_string(axis) + "] = " + formatNumber(b.min[axis]) + ", got "
                    + formatNumber(b.max[axis]));
    }
    b.material = materialIndex(o, path);
    if (o.contains("transform")) {
        const std::string transformPath = memberPath(path, "transform");
        b.transform = readTransform(o.value("transform"), transformPath);
        // As a plane's sides must be: the placed faces in the finite doubles, with an area.
        for (const Plane &face : boxFaces(b)) {
            const double area = glm::length(glm::cross(face.width, face.height));
            if (!isFinite(face.point) || !(area > 0.0) || !std::isfinite(area))
                fail(transformPath, "places the box's faces outside what a double holds (too large or too small)");
        }
    }
    return b;
}

// scale, rotate and translate (world = T Rz Ry Rx S own), or matrix alone.
Transform SceneReader::readTransform(const QJsonValue &value, const std::string &path) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"matrix", "rotate", "scale", "translate"});
    if (o.contains("matrix")) {
        for (const char *other : {"rotate", "scale", "translate"}) {
            if (o.contains(QLatin1String(other)))
                fail(memberPath(path, QLatin1String(other)),
                    "cannot be combined with matrix (give either matrix alone, or scale, rotate and translate)");
        }
        const std::string matrixPath = memberPath(path, "matrix");
        const Transform t = readMatrix(o.value("matrix"), matrixPath);
        checkInvertible(t, matrixPath);
        return t;
    }
    Transform t;
    const glm::dvec3 scale
        = o.contains("scale") ? readScale(o.value("scale"), memberPath(path, "scale")) : glm::dvec3(1.0);
    const glm::dvec3 angles
        = o.contains("rotate") ? vector3(o.value("rotate"), memberPath(path, "rotate")) : glm::dvec3(0.0);
    if (o.contains("translate"))
        t.translation = vector3(o.value("translate"), memberPath(path, "translate"));
    const glm::dmat3 scaling(glm::dvec3(scale.x, 0, 0), glm::dvec3(0, scale.y, 0), glm::dvec3(0, 0, scale.z));
    t.linear = rotationZ(angles.z) * rotationY(angles.y) * rotationX(angles.x) * scaling;
    checkInvertible(t, path);
    return t;
}

glm::dvec3 SceneReader::readScale(const QJsonValue &value, const std::string &path) const
{
    if (value.isDouble()) {
        const double s = number(value, path);
        if (!(s > 0.0))
            fail(path, "must be > 0 (a vector of three scales may mirror), got " + formatNumber(s));
        return glm::dvec3(s);
    }
    if (!value.isArray())
        fail(path, "must be a number > 0 or an array of 3 non-zero numbers, got " + describe(value));
    const glm::dvec3 s = vector3(value, path);
    for (int axis = 0; axis < 3; ++axis) {
        if (s[axis] == 0.0)
            fail(elementPath(path, axis), "must not be 0 (it would flatten the object)");
    }
    return s;
}

// 16 numbers, the 4x4 matrix row after row; the last row 0 0 0 1.
Transform SceneReader::readMatrix(const QJsonValue &value, const std::string &path) const
{
    constexpr int size = 16;
    if (!value.isArray() || value.toArray().size() != size) {
        const std::string got
            = value.isArray() ? "an array of " + std::to_string(value.toArray().size()) + " elements" : describe(value);
        fail(path, "must be an array of 16 numbers (the 4x4 matrix row after row), got " + got);
    }
    const QJsonArray array = value.toArray();
    double m[size];
    for (int i = 0; i < size; ++i)
        m[i] = number(array[i], elementPath(path, i));
    const double affineRow[4] = {0.0, 0.0, 0.0, 1.0};
    for (int column = 0; column < 4; ++column) {
        if (m[12 + column] != affineRow[column])
            fail(elementPath(path, 12 + column),
                "must be " + formatNumber(affineRow[column]) + ": the last row is 0 0 0 1 (an affine map), got "
                    + formatNumber(m[12 + column]));
    }
    Transform t;
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column)
            t.linear[column][row] = m[4 * row + column];
        t.translation[row] = m[4 * row + 3];
    }
    return t;
}

void SceneReader::checkInvertible(const Transform &transform, const std::string &path) const
{
    const glm::dmat3 &m = transform.linear;
    // |det| / (|c0| |c1| |c2|) is the determinant of the unit columns: no overflow or
    // underflow however large or small the scale.
    const auto c0 = direction(m[0]), c1 = direction(m[1]), c2 = direction(m[2]);
    const double relative = c0 && c1 && c2 ? std::abs(glm::determinant(glm::dmat3(*c0, *c1, *c2))) : 0.0;
    if (!(relative >= minRelativeDeterminant))
        fail(path,
            "must be invertible: |det| is " + formatNumber(relative)
                + " times the product of its columns' lengths, below 1e-12 (it flattens the object)");
    // The tracers carry normals by the inverse: it must exist in double precision too.
    const glm::dmat3 inverse = glm::inverse(m);
    const double det = glm::determinant(m);
    bool finite = std::isfinite(det) && det != 0.0;
    for (int column = 0; column < 3; ++column)
        finite = finite && isFinite(inverse[column]);
    if (!finite)
        fail(path, "its determinant or inverse is not finite as a double (a scale too large or too small)");
}

void SceneReader::readMesh(const QJsonValue &value, const std::string &path)
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"file", "material", "transform"});
    PendingMesh pending;
    pending.path = path;
    const std::string filePath = memberPath(path, "file");
    pending.file = text(required(o, "file", path), filePath);
    if (pending.file.isEmpty())
        fail(filePath, "must name an OBJ file, got an empty string");
    pending.mesh.file = pending.file.toStdString();
    pending.mesh.material = materialIndex(o, path);
    if (o.contains("transform")) {
        pending.mesh.transform = readTransform(o.value("transform"), memberPath(path, "transform"));
        pending.hasTransform = true;
    }
    m_meshes.push_back(std::move(pending));
}

RenderSettings SceneReader::readRender(const QJsonValue &value, const std::string &path) const
{
    const QJsonObject o = object(value, path);
    checkKeys(o, path, {"max_depth", "queue_size", "min_power", "samples_per_pixel", "shading"});
    RenderSettings r;
    if (o.contains("max_depth"))
        r.maxDepth = integer(
            o.value("max_depth"), memberPath(path, "max_depth"), renderRange::maxDepth.min, renderRange::maxDepth.max);
    if (o.contains("queue_size"))
        r.queueSize = integer(o.value("queue_size"), memberPath(path, "queue_size"), renderRange::queueSize.min,
            renderRange::queueSize.max);
    if (o.contains("min_power")) {
        r.minPower = number(o.value("min_power"), memberPath(path, "min_power"));
        if (r.minPower < 0.0)
            fail(memberPath(path, "min_power"), "must be >= 0, got " + formatNumber(r.minPower));
    }
    if (o.contains("samples_per_pixel"))
        r.samplesPerPixel = integer(o.value("samples_per_pixel"), memberPath(path, "samples_per_pixel"),
            renderRange::samplesPerPixel.min, renderRange::samplesPerPixel.max);
    if (o.contains("shading")) {
        const QString shading = text(o.value("shading"), memberPath(path, "shading"));
        if (shading == QLatin1String("raytrace"))
            r.shading = Shading::RayTrace;
        else if (shading == QLatin1String("phong"))
            r.shading = Shading::Phong;
        else
            fail(memberPath(path, "shading"), "must be \"raytrace\" or \"phong\", got " + quoted(shading));
    }
    return r;
}

std::vector<Image> SceneReader::loadTextures(std::vector<Material> &materials)
{
    std::vector<Image> textures;
    std::map<QString, int> indexOfFile; // canonical path -> index: each file is read once
    for (const PendingTexture &t : m_textures) {
        const QFileInfo info(QDir(QString::fromStdString(m_baseDir)).filePath(t.file));
        if (!info.exists())
            fail(t.path,
                "texture file " + quoted(t.file) + " not found (looked for " + info.filePath().toStdString() + ")");
        // A FIFO or device would block or never end: only plain files are images.
        if (!info.isFile())
            fail(t.path, "texture " + quoted(t.file) + " is not a regular file");
        const QString key = info.canonicalFilePath();
        auto it = indexOfFile.find(key);
        if (it == indexOfFile.end()) {
            if (textures.size() >= static_cast<std::size_t>(limits::maxTextures))
                fail(t.path,
                    "more than " + std::to_string(limits::maxTextures)
                        + " distinct texture files (the program's limit)");
            try {
                textures.push_back(readImage(info.filePath().toStdString(), m_imageBudget));
            } catch (const ImageError &e) {
                fail(t.path, e.what());
            }
            it = indexOfFile.emplace(key, static_cast<int>(textures.size()) - 1).first;
        }
        materials[static_cast<std::size_t>(t.material)].texture = it->second;
    }
    return textures;
}

// Each distinct OBJ file is read once (and its bytes charged once); every mesh naming it
// adds its triangles, placed by its own transform.
void SceneReader::loadMeshes(Scene &scene)
{
    // The files stamped before they are read: one saved again while it is read is read
    // again by the next load.
    std::vector<std::string> files;
    std::vector<Transform> transforms;
    for (const PendingMesh &pending : m_meshes) {
        files.push_back(QDir(QString::fromStdString(m_baseDir)).filePath(pending.file).toStdString());
        transforms.push_back(pending.mesh.transform);
    }
    const std::string key = m_meshes.empty() ? std::string() : MeshCache::keyOf(files, transforms);
    if (const std::optional<CachedMeshes> cached = MeshCache::find(key)) {
        for (std::size_t i = 0; i < m_meshes.size(); ++i) {
            Mesh mesh = m_meshes[i].mesh;
            mesh.firstTriangle = cached->meshes.at(i).firstTriangle;
            mesh.triangleCount = cached->meshes.at(i).triangleCount;
            scene.meshes.push_back(std::move(mesh));
        }
        scene.triangles = cached->triangles;
        return;
    }

    std::map<QString, ObjMesh> objOfFile; // canonical path -> the file, read
    long long bytes = 0;
    TriangleList::Data triangles;
    for (const PendingMesh &pending : m_meshes) {
        const std::string filePath = memberPath(pending.path, "file");
        const std::string name = printable(pending.file);
        const QFileInfo info(QDir(QString::fromStdString(m_baseDir)).filePath(pending.file));
        if (!info.exists())
            fail(filePath, name + ": no such file (looked for " + info.filePath().toStdString() + ")");
        // A FIFO or device would block or never end: only plain files are meshes.
        if (!info.isFile())
            fail(filePath, name + ": not a regular file");
        const int triangleRoom = limits::maxTriangles - static_cast<int>(triangles.triangles.size());
        const QString key = info.canonicalFilePath();
        auto it = objOfFile.find(key);
        if (it == objOfFile.end()) {
            if (bytes + info.size() > limits::maxSceneMeshFileBytes)
                fail(filePath,
                    name + ": its " + std::to_string(info.size()) + " bytes bring the scene's OBJ files to "
                        + std::to_string(bytes + info.size()) + " bytes, more than the limit of "
                        + std::to_string(limits::maxSceneMeshFileBytes));
            try {
                ObjMesh obj
                    = readObjFile(info.filePath().toStdString(), limits::maxSceneMeshFileBytes - bytes, triangleRoom);
                it = objOfFile.emplace(key, std::move(obj)).first;
            } catch (const ObjError &e) {
                fail(filePath, name + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") + ": " + e.what());
            }
            bytes += info.size();
        } else if (it->second.triangles.size() > static_cast<std::size_t>(triangleRoom)) {
            fail(filePath,
                name + ": the scene's meshes have more than " + std::to_string(limits::maxTriangles)
                    + " triangles together (the program's limit)");
        }
        Mesh mesh = pending.mesh;
        mesh.firstTriangle = static_cast<int>(triangles.triangles.size());
        appendTriangles(triangles, it->second, pending, static_cast<int>(scene.meshes.size()));
        mesh.triangleCount = static_cast<int>(triangles.triangles.size()) - mesh.firstTriangle;
        scene.meshes.push_back(std::move(mesh));
    }
    triangles.triangles.shrink_to_fit();
    if (!triangles.triangles.empty())
        scene.triangles = TriangleList(std::move(triangles));
    MeshCache::keep(key, {scene.triangles, scene.meshes});
}

// The file's triangles in the world: the transform applied, turned around where it mirrors
// (so that outward stays outward), zero-area ones dropped. The file's positions, normals
// and texture coordinates are kept once each, as the file has them (transformed), and the
// triangles index them: a closed mesh's corners are shared by six triangles.
void SceneReader::appendTriangles(
    TriangleList::Data &triangles, const ObjMesh &obj, const PendingMesh &pending, int meshIndex) const
{
    const std::string filePath = memberPath(pending.path, "file");
    const std::string transformPath = memberPath(pending.path, "transform");
    const std::string name = printable(pending.file);
    const Transform &transform = pending.mesh.transform;
    const bool mirrored = mirrors(transform);

    const int firstPosition = static_cast<int>(triangles.positions.size());
    const int firstNormal = static_cast<int>(triangles.normals.size());
    const int firstUv = static_cast<int>(triangles.uvs.size());
    triangles.positions.reserve(triangles.positions.size() + obj.positions.size());
    for (const glm::dvec3 &p : obj.positions)
        triangles.positions.push_back(transformPoint(transform, p));
    // transformNormal's inverse transpose, once for all of them (the same arithmetic).
    const glm::dmat3 normalMatrix = glm::transpose(glm::inverse(transform.linear));
    triangles.normals.reserve(triangles.normals.size() + obj.normals.size());
    for (const glm::dvec3 &n : obj.normals) {
        // The file's normals are finite and not zero (ObjFile), so they have a direction.
        triangles.normals.push_back(glm::normalize(normalMatrix * *direction(n)));
        if (!isFinite(triangles.normals.back()))
            fail(
                transformPath, "takes " + name + "'s vertex normals outside what a double holds (too extreme a scale)");
    }
    triangles.uvs.insert(triangles.uvs.end(), obj.uvs.begin(), obj.uvs.end());
    const glm::dvec3 *positions = triangles.positions.data() + firstPosition;

    // Grown by doubling, not to the exact size: a scene of many meshes would copy the ones
    // before each time.
    std::vector<TriangleList::Indexed> &out = triangles.triangles;
    const std::size_t needed = out.size() + obj.triangles.size();
    if (out.capacity() < needed)
        out.reserve(std::max(needed, 2 * out.capacity()));
    const std::size_t first = out.size();
    for (const ObjTriangle &objTriangle : obj.triangles) {
        std::array<ObjCorner, 3> corners = objTriangle.corners;
        if (mirrored)
            std::swap(corners[1], corners[2]);
        std::array<glm::dvec3, 3> vertices;
        for (std::size_t k = 0; k < 3; ++k)
            vertices[k] = positions[corners[k].position];
        const glm::dvec3 cross = glm::cross(vertices[1] - vertices[0], vertices[2] - vertices[0]);
        const double length = glm::length(cross);
        if (!std::isfinite(length)) {
            const std::string at = name + ":" + std::to_string(objTriangle.line) + ": ";
            for (const glm::dvec3 &v : vertices) {
                if (!isFinite(v))
                    fail(transformPath, at + "takes this face outside what a double holds");
            }
            fail(filePath, at + "the face is too large for double precision (its edges' cross product overflows)");
        }
        // Zero area in double precision (also where |cross|^2 underflows): no normal, and
        // no ray can hit it.
        if (!(length > 0.0))
            continue;
        const bool smooth = corners[0].normal >= 0 && corners[1].normal >= 0 && corners[2].normal >= 0;
        const bool mapped = corners[0].uv >= 0 && corners[1].uv >= 0 && corners[2].uv >= 0;
        TriangleList::Indexed triangle;
        for (std::size_t k = 0; k < 3; ++k) {
            triangle.position[k] = firstPosition + corners[k].position;
            if (smooth)
                triangle.normal[k] = firstNormal + corners[k].normal;
            if (mapped)
                triangle.uv[k] = firstUv + corners[k].uv;
        }
        triangle.mesh = meshIndex;
        out.push_back(triangle);
    }
    if (out.size() == first)
        fail(filePath,
            name + ": every face has zero area" + (pending.hasTransform ? " (after the transform)" : "")
                + ": nothing to draw");
}

std::optional<QString> SceneReader::readSkyboxName(const QJsonObject &root) const
{
    const QJsonValue value = root.value("skybox");
    if (value.isUndefined() || value.isNull())
        return std::nullopt;
    if (!value.isString())
        fail("skybox", "must be a folder or bundled skybox name, or null, got " + describe(value));
    return value.toString();
}

CubeMap SceneReader::loadSkybox(const QString &name)
{
    const auto folder = findSkyboxFolder(name.toStdString(), m_baseDir);
    if (!folder) {
        std::string bundled;
        for (const std::string &b : bundledSkyboxNames())
            bundled += (bundled.empty() ? "" : ", ") + b;
        fail("skybox",
            "unknown skybox " + quoted(name)
                + ": no such folder next to the scene and no bundled skybox of that name (bundled: "
                + (bundled.empty() ? std::string("none") : bundled) + ")");
    }
    try {
        return loadCubeMap(*folder, m_imageBudget);
    } catch (const ImageError &e) {
        fail("skybox", e.what());
    }
}

Scene SceneReader::read(const QByteArray &json)
{
    const QJsonObject root = parseDocument(json);
    readVersion(root);
    checkKeys(root, "",
        {"version", "camera", "skybox", "ambient", "lights", "materials", "spheres", "planes", "boxes", "meshes",
            "render"});

    Scene scene;
    scene.fileName = m_file;
    scene.camera = readCamera(required(root, "camera", ""), "camera");
    const QJsonObject extra = root.value("extra").toObject();
    scene.title = extra.value("title").toString().toStdString();
    scene.description = extra.value("description").toString().toStdString();
    const std::optional<QString> skyboxName = readSkyboxName(root);
    if (root.contains("ambient"))
        scene.ambient = color(root.value("ambient"), "ambient");

    const QJsonArray lights = list(root, "lights", limits::maxLights, "lights");
    for (int i = 0; i < lights.size(); ++i)
        scene.lights.push_back(readLight(lights[i], elementPath("lights", i)));

    // QJsonObject iterates in key order, so material indices do not depend on how the
    // file orders them. A key "extra" here is the tools' object, like everywhere else.
    const QJsonObject materials = object(required(root, "materials", ""), "materials");
    const int materialCount = materials.size() - (materials.contains("extra") ? 1 : 0);
    if (materialCount > limits::maxMaterials)
        fail("materials",
            "has " + std::to_string(materialCount) + " materials, more than the limit of "
                + std::to_string(limits::maxMaterials));
    for (auto it = materials.begin(); it != materials.end(); ++it) {
        if (it.key() == QLatin1String("extra")) {
            checkExtra(it.value(), "materials.extra");
            continue;
        }
        scene.materials.push_back(readMaterial(it.key(), it.value(), memberPath("materials", it.key())));
        m_materialIndex.emplace(it.key(), static_cast<int>(m_materialNames.size()));
        m_materialNames.push_back(it.key());
    }

    const QJsonArray spheres = list(root, "spheres", limits::maxSpheres, "spheres");
    for (int i = 0; i < spheres.size(); ++i) {
        std::optional<Bounce> bounce;
        std::vector<int> keyMaterials;
        scene.spheres.push_back(readSphere(spheres[i], elementPath("spheres", i), bounce, keyMaterials));
        if (bounce)
            scene.motions.push_back({i, *bounce});
        if (!keyMaterials.empty())
            scene.keyMaterials.push_back({i, std::move(keyMaterials)});
    }
    const QJsonArray planes = list(root, "planes", limits::maxPlanes, "planes");
    for (int i = 0; i < planes.size(); ++i)
        scene.planes.push_back(readPlane(planes[i], elementPath("planes", i)));
    const QJsonArray boxes = list(root, "boxes", limits::maxBoxes, "boxes");
    for (int i = 0; i < boxes.size(); ++i)
        scene.boxes.push_back(readBox(boxes[i], elementPath("boxes", i)));
    const QJsonArray meshes = list(root, "meshes", limits::maxMeshes, "meshes");
    for (int i = 0; i < meshes.size(); ++i)
        readMesh(meshes[i], elementPath("meshes", i));
    if (root.contains("render"))
        scene.render = readRender(root.value("render"), "render");

    // The files, after every cheap check: the meshes' OBJ files, the textures, the skybox.
    loadMeshes(scene);
    // The images' time budget starts here: a large mesh's reading is not theirs to pay.
    m_imageBudget = ImageBudget(imageBudgetLimits());
    scene.textures = loadTextures(scene.materials);
    if (skyboxName)
        scene.skybox = loadSkybox(*skyboxName);
    return scene;
}

} // namespace

SceneError::SceneError(std::string file, std::string jsonPath, std::string problem, int line, int column)
    : std::runtime_error(formatMessage(file, jsonPath, problem, line, column))
    , m_file(std::move(file))
    , m_jsonPath(std::move(jsonPath))
    , m_problem(std::move(problem))
    , m_line(line)
    , m_column(column)
{
}

Scene loadSceneFile(const std::string &path)
{
    const QString name = QString::fromStdString(path);
    const QFileInfo info(name);
    if (!info.exists())
        throw SceneError(path, "", "no such file");
    if (info.isDir())
        throw SceneError(path, "", "is a folder, not a scene file");
    // A FIFO or device could block or never end: only plain files are read.
    if (!info.isFile())
        throw SceneError(path, "", "is not a regular file");
    if (info.size() > limits::maxSceneFileBytes)
        throw SceneError(path, "",
            "is " + std::to_string(info.size()) + " bytes, more than the limit of "
                + std::to_string(limits::maxSceneFileBytes) + " bytes");
    QFile file(name);
    if (!file.open(QIODevice::ReadOnly))
        throw SceneError(path, "", "cannot open: " + file.errorString().toStdString());
    // One byte more than the limit, so a file that grew since the check is still refused.
    const QByteArray json = file.read(limits::maxSceneFileBytes + 1);
    if (file.error() != QFileDevice::NoError)
        throw SceneError(path, "", "cannot read: " + file.errorString().toStdString());
    return parseScene(json, path, info.path().toStdString());
}

Camera SceneReader::readView(const QByteArray &json)
{
    const QJsonObject root = parseDocument(json);
    checkKeys(root, "", {"version", "camera", "render", "size", "scene"});
    return readCamera(required(root, "camera", ""), "camera");
}

Camera parseViewCamera(const QByteArray &json, const std::string &fileName)
{
    return SceneReader(fileName, ".").readView(json);
}

Scene parseScene(const QByteArray &json, const std::string &fileName, const std::string &baseDir)
{
    return SceneReader(fileName, baseDir).read(json);
}

CubeMap loadSceneSkybox(const std::string &value, const std::string &fileName, const std::string &baseDir)
{
    return SceneReader(fileName, baseDir).loadSkybox(QString::fromStdString(value));
}

} // namespace rt
