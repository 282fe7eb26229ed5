// Shader unit harness: the GLSL tracer's own intersection, optics and texel functions
// (raytrace_shaders/geometry.glsl, optics.glsl, texels.glsl, boxes.glsl and triangles.glsl, the very files glsl.frag
// includes, assembled by app/shader/ShaderSource) compiled into a small compute shader,
// fed tables of hard inputs through a buffer (and texels through a buffer texture, as
// glsl.frag gets them), and compared with expectations worked out here in long double
// from the same float inputs the GPU saw. So the error measured is the
// shader's arithmetic alone, in single precision, on the driver that runs it.
//
// The CPU reference (app/reference) is run on the same tables against the same
// expectations, with bounds for double precision; the texel lookups, which have no
// closed form worth writing twice, are compared with the reference's.
//
// Every table is printed: case, quantity, exact value, shader error, reference error,
// bound. docs/numerical-stability.md lists the hard cases and summarises the errors.
#include "context/HeadlessContext.h"
#include "gl/SceneBuffers.h"
#include "glcore/GlObjects.h"
#include "glcore/GlProgram.h"
#include "reference/Optics.h"
#include "reference/PlaneIntersection.h"
#include "reference/RayOffset.h"
#include "reference/SkyboxLookup.h"
#include "reference/SphereIntersection.h"
#include "reference/TextureLookup.h"
#include "scene/Scene.h"
#include "shader/ShaderSource.h"
#include "support/TestMeshes.h"

#include <QtTest>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <vector>

using namespace rt;

namespace {

// ---- exact arithmetic --------------------------------------------------------------------

// The expectations: long double (64-bit significand on x86-64) from float inputs, whose
// products are exact in it; every formula below is also the cancellation-free one, so the
// expectation is good to ~1e-18 relative, far beyond the float results it judges.
using Real = long double;
using RVec = glm::vec<3, Real>;

RVec exact(const glm::vec3 &v)
{
    return RVec(v);
}

// Unit roundoff of the two precisions.
constexpr double floatEps = FLT_EPSILON / 2; // 2^-24
constexpr double doubleEps = DBL_EPSILON / 2; // 2^-53

// The spacing of floats at x (the unit in the last place), for errors in ulps.
double floatUlp(double x)
{
    const float f = std::abs(static_cast<float>(x));
    return f == 0.0f ? static_cast<double>(FLT_TRUE_MIN) : static_cast<double>(std::nextafter(f, FLT_MAX) - f);
}

glm::vec3 toFloat(const glm::dvec3 &v)
{
    return glm::vec3(v);
}

// ---- the harness's compute shader ----------------------------------------------------------

// One case and its result, as the shader's std430 buffers hold them.
enum Kernel {
    SphereKernel,
    PlaneKernel,
    RefractionKernel,
    ReflectionKernel,
    OffsetKernel,
    BoxKernel,
    SkyKernel,
    TextureKernel,
    BoundsKernel,
    TriangleKernel
};

struct GpuCase {
    glm::vec4 v[6] {};
    glm::ivec4 kernel {0};
};
struct GpuResult {
    glm::vec4 a {0.0f};
    glm::vec4 b {0.0f};
};
static_assert(sizeof(GpuCase) == 112 && sizeof(GpuResult) == 32, "std430 layout of the harness buffers");

// The harness's own main, appended to the modules. Each kernel calls
// one function exactly as glsl.frag does (cosi = -n.v for refraction, as shade_ray).
const char *const harnessMain = R"(
layout(local_size_x = 64) in;

struct NumericsCase { vec4 v[6]; ivec4 kernel; };
struct NumericsResult { vec4 a; vec4 b; };
layout(std430, binding = 0) readonly restrict buffer Cases { NumericsCase cases[]; };
layout(std430, binding = 1) writeonly restrict buffer Results { NumericsResult results[]; };
uniform int case_count;

void main()
{
    int i = int(gl_GlobalInvocationID.x);
    if (i >= case_count)
        return;
    NumericsCase k = cases[i];
    vec4 a = vec4(0.0), b = vec4(0.0);
    float dist;
    if (k.kernel.x == 0) {        // sphere: origin, direction, centre + radius, anchor
        bool hit = line_sphere_intersection(k.v[0].xyz, k.v[1].xyz, sphere(k.v[2].xyz, k.v[2].w, 0, k.v[3].xyz), dist);
        a = vec4(hit ? 1.0 : 0.0, dist, 0.0, 0.0);
    } else if (k.kernel.x == 1) { // plane: origin, direction, point, width, height, normal
        plane p = plane(k.v[2].xyz, k.v[5].xyz, k.v[3].xyz, k.v[4].xyz, 0);
        bool hit = line_plane_intersection(k.v[0].xyz, k.v[1].xyz, p, dist);
        a = vec4(hit ? 1.0 : 0.0, dist, 0.0, 0.0);
    } else if (k.kernel.x == 2) { // refraction: incident, normal facing it, eta
        vec3 t;
        float cosi = -dot(k.v[1].xyz, k.v[0].xyz);
        float kr = refraction(k.v[0].xyz, k.v[1].xyz, cosi, t, k.v[2].x);
        a = vec4(t, kr);
        b = vec4(1.0 - kr, cosi, 0.0, 0.0);
    } else if (k.kernel.x == 3) { // reflection: incident, normal
        a = vec4(reflection(k.v[0].xyz, k.v[1].xyz), 0.0);
    } else if (k.kernel.x == 4) { // offset: surface point, side normal and the surface's min_offset
        a = vec4(offset_from_surface(k.v[0].xyz, k.v[1].xyz, k.v[1].w), 0.0);
    } else if (k.kernel.x == 5) { // box, the slab test: origin, direction, min, max
        int face;
        bool hit = line_box_intersection(k.v[0].xyz, slab_inverse(k.v[1].xyz), k.v[2].xyz, k.v[3].xyz, dist, face);
        a = vec4(hit ? 1.0 : 0.0, dist, float(face), 0.0);
    } else if (k.kernel.x == 6) { // skybox: direction, faces (first texel, side)
        a = vec4(bilinear_texels(sky_texels(k.v[0].xyz, ivec2(k.v[1].xy))), 0.0);
    } else if (k.kernel.x == 7) { // texture: (u, v), offset_size (first texel, width, height)
        a = vec4(bilinear_texels(texture_texels(ivec4(k.v[1]), k.v[0].xy)), 0.0);
    } else if (k.kernel.x == 8) { // the hierarchy's node test: origin, direction, lo, hi, limit
        bool entered = bounds_entered(k.v[0].xyz, slab_inverse(k.v[1].xyz), k.v[2].xyz, k.v[3].xyz, k.v[4].x);
        a = vec4(entered ? 1.0 : 0.0, 0.0, 0.0, 0.0);
    } else if (k.kernel.x == 9) { // triangle, the watertight test: origin, direction, vertices a, b, c
        vec3 barycentric;
        bool hit = line_triangle_intersection(k.v[0].xyz, triangle_ray_setup(k.v[1].xyz), k.v[2].xyz, k.v[3].xyz,
                                              k.v[4].xyz, dist, barycentric);
        a = vec4(hit ? 1.0 : 0.0, dist, 0.0, 0.0);
        b = vec4(barycentric, 0.0);
    }
    results[i] = NumericsResult(a, b);
}
)";

// The harness is a compute shader: GLSL 4.30 or later, and two OpenGL 4.3 entry points
// that the tracer's own table (GlFunctions, OpenGL 4.1) leaves out.
constexpr int computeGlslVersion = 450;
struct ComputeFunctions {
    explicit ComputeFunctions(const GlProcResolver &resolve)
    {
        std::string missing;
        resolveGlFunction(glDispatchCompute, resolve, "glDispatchCompute", missing);
        resolveGlFunction(glMemoryBarrier, resolve, "glMemoryBarrier", missing);
        if (!missing.empty())
            throw GlError("the GL context lacks " + missing);
    }
    PFNGLDISPATCHCOMPUTEPROC glDispatchCompute = nullptr;
    PFNGLMEMORYBARRIERPROC glMemoryBarrier = nullptr;
};

class ShaderHarness {
public:
    ShaderHarness()
        : m_context(createHeadlessContext(Backend::Egl, GlProfile::Core))
        , m_gl(m_context->resolver())
        , m_compute(m_context->resolver())
    {
        // The tracer's standalone modules as glsl.frag gets them, each compiled directly;
        // assembleShader puts `#version` first, so the later files' copies of that line go.
        // A compute shader needs GLSL 4.30; the modules are the tracer's 4.10 text.
        const std::string version = glslVersionLine(computeGlslVersion);
        std::string source = version;
        for (const char *module : {"geometry.glsl", "optics.glsl", "texels.glsl", "boxes.glsl", "triangles.glsl"}) {
            std::string text = assembleShader(module, "", computeGlslVersion);
            if (text.rfind(version, 0) != 0)
                throw ShaderSourceError("assembleShader no longer starts with " + version);
            source += text.erase(0, version.size());
        }
        source += harnessMain;
        m_program.emplace(m_gl, std::vector<ShaderStage> {{GL_COMPUTE_SHADER, source, "the numerics harness"}},
            "the numerics harness");
        m_caseCount = m_program->uniformLocation("case_count");
        m_texels = m_program->uniformLocation("texels");
        setTexels({glm::vec4(0.0f)});
        m_gl.check("creating the harness");
    }

    // The texel buffer the lookup kernels read, as glsl.frag's (RGBA32F, texture unit 1).
    void setTexels(const std::vector<glm::vec4> &texels)
    {
        m_gl.glBindBuffer(GL_TEXTURE_BUFFER, m_texelBuffer.name());
        m_gl.glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(texels.size() * sizeof(glm::vec4)), texels.data(),
            GL_STATIC_DRAW);
        m_gl.glActiveTexture(GL_TEXTURE1);
        m_gl.glBindTexture(GL_TEXTURE_BUFFER, m_texelTexture.name());
        m_gl.glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, m_texelBuffer.name());
        m_gl.glUseProgram(m_program->name());
        m_gl.glUniform1i(m_texels, 1);
        m_gl.check("uploading the harness's texels");
    }

    std::string renderer() const { return reinterpret_cast<const char *>(m_gl.glGetString(GL_RENDERER)); }

    std::vector<GpuResult> run(const std::vector<GpuCase> &cases)
    {
        const GLsizeiptr caseBytes = static_cast<GLsizeiptr>(cases.size() * sizeof(GpuCase));
        const GLsizeiptr resultBytes = static_cast<GLsizeiptr>(cases.size() * sizeof(GpuResult));
        m_gl.glUseProgram(m_program->name());
        m_gl.glBindBuffer(GL_SHADER_STORAGE_BUFFER, m_cases.name());
        m_gl.glBufferData(GL_SHADER_STORAGE_BUFFER, caseBytes, cases.data(), GL_STATIC_DRAW);
        m_gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, m_cases.name());
        m_gl.glBindBuffer(GL_SHADER_STORAGE_BUFFER, m_results.name());
        m_gl.glBufferData(GL_SHADER_STORAGE_BUFFER, resultBytes, nullptr, GL_DYNAMIC_READ);
        m_gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, m_results.name());
        m_gl.glUniform1i(m_caseCount, static_cast<GLint>(cases.size()));
        m_compute.glDispatchCompute(static_cast<GLuint>((cases.size() + 63) / 64), 1, 1);
        m_compute.glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        std::vector<GpuResult> results(cases.size());
        m_gl.glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, resultBytes, results.data());
        m_gl.check("running the harness");
        return results;
    }

private:
    std::unique_ptr<HeadlessContext> m_context;
    GlFunctions m_gl;
    ComputeFunctions m_compute;
    GlBuffer m_cases {m_gl};
    GlBuffer m_results {m_gl};
    GlBuffer m_texelBuffer {m_gl};
    GlTexture m_texelTexture {m_gl};
    std::optional<GlProgram> m_program;
    GLint m_caseCount = -1;
    GLint m_texels = -1;
};

// ---- the printed table ---------------------------------------------------------------------

// One measured quantity of one case: the exact value, the shader's and the reference's
// errors, each against its bound.
struct Row {
    QString name;
    QString quantity;
    double exact = 0.0;
    double shaderError = 0.0;
    double shaderBound = 0.0;
    double referenceError = 0.0;
    double referenceBound = 0.0;
    QString unit; // how the errors are measured: "abs" (absolute), "rad" (an angle)
    double ulpOf = NAN; // the value whose float ulp the printed ulps count: exact, unless set

    bool passes() const { return shaderError <= shaderBound && referenceError <= referenceBound; }
};

// Prints the table and fails on the first row out of bounds, naming it.
void checkTable(const char *title, const std::vector<Row> &rows)
{
    qInfo("%s", title);
    qInfo("  %-44s %-10s %14s %11s %9s %11s %11s %11s %s", "case", "quantity", "exact", "shader err", "(ulps)", "bound",
        "ref err", "ref bound", "");
    for (const Row &row : rows) {
        // Absolute errors of a value also in float ulps of that value, for a feel of scale.
        const double ulpOf = std::isnan(row.ulpOf) ? row.exact : row.ulpOf;
        const QString ulps = row.unit == QLatin1String("abs") && ulpOf != 0.0
            ? QString::number(row.shaderError / floatUlp(ulpOf), 'f', 1)
            : QString();
        qInfo("  %-44s %-10s %14.7g %11.3g %9s %11.3g %11.3g %11.3g %s%s", qPrintable(row.name),
            qPrintable(row.quantity), row.exact, row.shaderError, qPrintable(ulps), row.shaderBound, row.referenceError,
            row.referenceBound, qPrintable(row.unit), row.passes() ? "" : "  <-- OUT OF BOUNDS");
    }
    for (const Row &row : rows)
        QVERIFY2(row.passes(),
            qPrintable(QStringLiteral("%1 %2: shader error %3 (bound %4), reference error %5 (bound %6) %7")
                           .arg(row.name, row.quantity)
                           .arg(row.shaderError)
                           .arg(row.shaderBound)
                           .arg(row.referenceError)
                           .arg(row.referenceBound)
                           .arg(row.unit)));
}

// A hit-or-miss outcome as an error: 0 when it agrees with the exact one, else infinite.
constexpr double wrongOutcome = HUGE_VAL;

// ---- sphere cases --------------------------------------------------------------------------

struct SphereCase {
    QString name;
    glm::vec3 origin;
    glm::vec3 direction;
    glm::vec3 center;
    float radius;
    // Where the exact hit/miss decision is closer than float rounding can resolve (the
    // line passes within a few ulps of tangency), only the distance of a hit is judged.
    bool outcomeResolvable = true;
};

struct ExactSphereHit {
    bool hit = false;
    Real t = 0;
    Real cosine = 1; // cos of the angle between the ray and the normal at the hit
};

// The nearest t > 0 of |O + tD - C| = R for the float ray and sphere, D as given (not
// renormalised): the discriminant as a(R - |v|)(R + |v|) with v the centre's perpendicular
// to the line, and the roots q/a, c/q (the stable quadratic, in long double).
ExactSphereHit exactSphereHit(const SphereCase &s)
{
    const RVec f = exact(s.origin) - exact(s.center);
    const RVec d = exact(s.direction);
    const Real r = s.radius;
    const Real a = glm::dot(d, d);
    const Real halfB = glm::dot(d, f);
    const Real lineDistance = glm::length(f - (halfB / a) * d);
    const Real discriminant = a * (r - lineDistance) * (r + lineDistance);
    if (discriminant < 0)
        return {};
    const Real c = glm::dot(f, f) - r * r;
    const Real q = -(halfB + std::copysign(std::sqrt(discriminant), halfB));
    Real t0 = q / a, t1 = q != 0 ? c / q : q / a;
    if (t0 > t1)
        std::swap(t0, t1);
    const Real t = t0 > 0 ? t0 : t1;
    if (!(t > 0))
        return {};
    return {true, t, std::sqrt(discriminant) / (std::sqrt(a) * r)};
}

// The bound on a hit distance, the smaller of two:
// - what rounding of the inputs can do: eps times their magnitude (|O - C|, R, t), moved
//   along the ray by 1 / cosine of incidence; 16 eps covers the handful of operations;
// - what the offset rule needs (docs/tracing-conventions.md): the hit within an eighth of
//   eps(P) = 1e-4 (1 + max|P|) of the surface along its normal, P camera-relative (the
//   harness's coordinates are), so a spawned ray starts on the side it was sent to.
// The first binds where the inputs are small, the second where a far centre (the ground's,
// 1e4 away) makes the first loose.
double distanceBound(double inputScale, const glm::dvec3 &hit, double cosine, double eps)
{
    const double rounding = 16.0 * eps * inputScale / std::max(cosine, 1e-7);
    const glm::dvec3 p = glm::abs(hit);
    const double offsetRule = 1e-4 * (1.0 + std::max({p.x, p.y, p.z})) / 8.0 / std::max(cosine, 1e-7);
    return eps == floatEps ? std::min(rounding, offsetRule) : rounding;
}

double sphereBound(const SphereCase &s, const ExactSphereHit &e, double eps)
{
    const double f = glm::length(glm::dvec3(s.origin) - glm::dvec3(s.center));
    const double scale = std::max({f, static_cast<double>(s.radius), static_cast<double>(e.t)});
    const glm::dvec3 hit = glm::dvec3(s.origin) + static_cast<double>(e.t) * glm::dvec3(s.direction);
    return distanceBound(scale, hit, static_cast<double>(e.cosine), eps);
}

glm::vec3 unit(const glm::dvec3 &v)
{
    return toFloat(glm::normalize(v));
}

std::vector<SphereCase> sphereCases()
{
    std::vector<SphereCase> cases;
    const glm::vec3 origin0(0.0f);
    // Easy cases first: what every other row is a variation of.
    cases.push_back({"unit sphere head-on", {0, 0, 5}, {0, 0, -1}, origin0, 1.0f});
    cases.push_back({"unit sphere off-axis 0.6", {0.6f, 0, 5}, {0, 0, -1}, origin0, 1.0f});
    cases.push_back({"oblique, offset sphere", {-4, -3, 11}, unit({1, 1, -2.5}), {1, 2, -1.5}, 2.0f});
    // Grazing: the line at distance R (1 -+ delta) from the centre; the discriminant is
    // 2 R^2 delta, tiny, of either sign. Below ~1e-6 float cannot tell the two apart.
    for (double delta : {1e-2, 1e-4, 1e-5}) {
        for (int sign : {-1, 1}) {
            const float x = static_cast<float>(1.0 + sign * delta);
            cases.push_back({QStringLiteral("grazing, line at R(1%1%2)").arg(sign < 0 ? "-" : "+").arg(delta),
                {x, 0, 5}, {0, 0, -1}, origin0, 1.0f});
        }
    }
    for (int sign : {-1, 1}) {
        const float x = std::nextafter(1.0f, sign < 0 ? 0.0f : 2.0f);
        SphereCase c {QStringLiteral("grazing, line 1 ulp %1 R").arg(sign < 0 ? "inside" : "outside"), {x, 0, 5},
            {0, 0, -1}, origin0, 1.0f};
        c.outcomeResolvable = false;
        cases.push_back(c);
    }
    // Oblique grazing ray, not axis aligned: the perpendicular is computed, not given.
    {
        const glm::dvec3 d = glm::normalize(glm::dvec3(0.3, -0.2, -1.0));
        const glm::dvec3 side = glm::normalize(glm::cross(d, glm::dvec3(0, 1, 0)));
        for (double delta : {1e-3, -1e-3}) {
            const glm::dvec3 o = glm::dvec3(0.5, 0.25, -0.5) + (1.0 + delta) * 0.75 * side - 6.0 * d;
            cases.push_back(
                {QStringLiteral("oblique grazing, R(1%1%2)").arg(delta < 0 ? "-" : "+").arg(std::abs(delta)),
                    toFloat(o), toFloat(d), {0.5f, 0.25f, -0.5f}, 0.75f});
        }
    }
    // Tiny sphere far away: radius 1e-3 at distance 1e3, the ray 6e-4 and 9e-4 off centre:
    // b^2 and 4ac are ~4e6 and differ by ~1e-6, beyond float's reach in the textbook form.
    for (float off : {0.0f, 6e-4f, 9e-4f, 1.1e-3f})
        cases.push_back({QStringLiteral("r 1e-3 at distance 1e3, %1 off axis").arg(off), {off, 0, 0}, {0, 0, 1},
            {0, 0, 1000}, 1e-3f});
    cases.push_back({"r 1e-3 at distance 1e3, oblique", {0, 0, 0}, unit({1, 1, 1}),
        toFloat(glm::normalize(glm::dvec3(1, 1, 1)) * 1000.0 + glm::dvec3(4e-4, -3e-4, 0)), 1e-3f});
    // Huge ground: radius 1e4 centred 1e4 below the surface, viewer 1.5 above it. The near
    // root is tiny beside |f| ~ 1e4: q/a would cancel, c/q keeps it.
    const glm::vec3 groundCenter(0, -10001.5f, 0);
    for (double depression : {90.0, 30.0, 5.0, 2.0}) {
        const double a = depression * M_PI / 180.0;
        cases.push_back({QStringLiteral("ground r 1e4, looking %1 deg down").arg(depression), origin0,
            unit({std::cos(a), -std::sin(a), 0.3 * std::cos(a)}), groundCenter, 10000.0f});
    }
    cases.push_back({"ground r 1e4, looking up (miss)", origin0, unit({0.2, 1, 0}), groundCenter, 10000.0f});
    // An origin 4.6e-4 above the ground, 3.6 from the point below the viewer, heading in
    // at 85 deg from the normal: under half an ulp of |O - C| ~ 1e4 (4.9e-4), so c as
    // (|f| - R)(|f| + R) was 0, the near root (~5e-3) was dropped and the far one taken
    // (tests/data/differential/glass_plane_over_glass_ground_*). Measured from the anchor,
    // the surface point nearest the viewer, c keeps its digits.
    {
        const glm::dvec3 center(groundCenter);
        const double r = 3.6, radius = 10000.0;
        const glm::dvec3 onSurface(r * 0.96, center.y + std::sqrt(radius * radius - r * r), r * 0.28);
        const glm::dvec3 normal = glm::normalize(onSurface - center);
        const glm::dvec3 tangent = glm::normalize(glm::cross(normal, glm::dvec3(0, 0, 1)));
        const double a = 85.0 * M_PI / 180.0;
        cases.push_back(
            {"ground r 1e4, origin 4.6e-4 above it heading in at 85 deg", toFloat(onSurface + 4.6e-4 * normal),
                toFloat(glm::normalize(std::sin(a) * tangent - std::cos(a) * normal)), groundCenter, 10000.0f});
    }
    cases.push_back({"ground r 1e4, horizon ray (miss)", origin0, unit({1, 0, 0}), groundCenter, 10000.0f});
    // Origins on, just inside and just outside a surface (1e-3 of the radius, and a float
    // step). Exactly on: c = 0, the roots are 0 and the far side; t = 0 is no hit.
    cases.push_back({"origin on surface, heading in", {0, 0, 2}, {0, 0, -1}, origin0, 2.0f});
    cases.push_back({"origin on surface, heading out", {0, 0, 2}, {0, 0, 1}, origin0, 2.0f});
    cases.push_back({"origin on surface, tangent", {0, 0, 2}, {1, 0, 0}, origin0, 2.0f});
    cases.push_back({"origin 1e-3 R inside, heading out", {0, 0, 1.998f}, {0, 0, 1}, origin0, 2.0f});
    cases.push_back({"origin 1e-3 R inside, heading in", {0, 0, 1.998f}, {0, 0, -1}, origin0, 2.0f});
    cases.push_back({"origin 1e-3 R outside, heading in", {0, 0, 2.002f}, {0, 0, -1}, origin0, 2.0f});
    cases.push_back({"origin 1e-3 R outside, heading out", {0, 0, 2.002f}, {0, 0, 1}, origin0, 2.0f});
    cases.push_back({"origin 1 ulp inside, heading out", {0, 0, std::nextafter(2.0f, 0.0f)}, {0, 0, 1}, origin0, 2.0f});
    cases.push_back(
        {"origin 1 ulp outside, heading in", {0, 0, std::nextafter(2.0f, 3.0f)}, {0, 0, -1}, origin0, 2.0f});
    cases.push_back({"origin at the centre", {1, 2, 3}, unit({-1, 2, 0.5}), {1, 2, 3}, 0.5f});
    cases.push_back({"origin inside, oblique", {0.2f, -0.1f, 0.3f}, unit({0.4, 0.8, -0.1}), origin0, 1.0f});
    // Far from the origin in world terms the host shifts everything camera-relative; what
    // remains is a sphere far from the viewer.
    cases.push_back({"r 100 at distance 1e4", origin0, {0, 0, -1}, {30, -40, -10000}, 100.0f});
    cases.push_back({"sphere behind the ray (miss)", {0, 0, 5}, {0, 0, 1}, origin0, 1.0f});
    return cases;
}

// ---- plane cases ---------------------------------------------------------------------------

struct PlaneCase {
    QString name;
    glm::vec3 origin;
    glm::vec3 direction;
    glm::vec3 point;
    glm::vec3 width;
    glm::vec3 height;
};

struct ExactPlaneHit {
    bool hit = false;
    Real t = 0;
    Real u = 0, v = 0;
    Real cosine = 1; // |N.D| / |N||D|
};

// Cramer's rule on O + tD = P + u w + v h in long double (products of floats are exact).
ExactPlaneHit exactPlaneHit(const PlaneCase &p)
{
    const RVec w = exact(p.width), h = exact(p.height), d = exact(p.direction);
    const RVec n = glm::cross(w, h);
    const Real denominator = glm::dot(n, d);
    if (denominator == 0)
        return {};
    const RVec toPoint = exact(p.point) - exact(p.origin);
    const RVec m = glm::cross(toPoint, d);
    ExactPlaneHit e;
    e.t = glm::dot(n, toPoint) / denominator;
    e.u = glm::dot(m, h) / denominator;
    e.v = -glm::dot(m, w) / denominator;
    e.cosine = std::abs(denominator) / (glm::length(n) * glm::length(d));
    e.hit = e.t > 0 && e.u >= 0 && e.u <= 1 && e.v >= 0 && e.v <= 1;
    return e;
}

// As sphereBound, for a plane.
double planeBound(const PlaneCase &p, const ExactPlaneHit &e, double eps)
{
    const double scale
        = std::max({glm::length(glm::dvec3(p.origin) - glm::dvec3(p.point)), static_cast<double>(glm::length(p.width)),
            static_cast<double>(glm::length(p.height)), static_cast<double>(e.t)});
    const glm::dvec3 hit = glm::dvec3(p.origin) + static_cast<double>(e.t) * glm::dvec3(p.direction);
    return distanceBound(scale, hit, static_cast<double>(e.cosine), eps);
}

std::vector<PlaneCase> planeCases()
{
    std::vector<PlaneCase> cases;
    // A 4 x 4 square in z = 0 from (-2, -2), normal +Z.
    const glm::vec3 p(-2, -2, 0), w(4, 0, 0), h(0, 4, 0);
    cases.push_back({"head-on, centre", {0, 0, 3}, {0, 0, -1}, p, w, h});
    cases.push_back({"from behind", {0.5f, -1, -3}, {0, 0, 1}, p, w, h});
    cases.push_back({"oblique", {-3, 1, 4}, unit({0.7, -0.2, -1}), p, w, h});
    cases.push_back(
        {"skew parallelogram", {1, 1, 2}, unit({-0.1, 0.3, -1}), {-1, -1, 0.5f}, {3, 0.5f, 0}, {0.8f, 2.5f, -0.25f}});
    // Nearly parallel: from height 1e-3 .. 1e-6 above the plane at slope s, the hit is at
    // height / s along the ray (kept inside the square by a far-away start).
    for (double slope : {1e-2, 1e-4, 1e-6}) {
        const double height = 1.5 * slope;
        cases.push_back({QStringLiteral("nearly parallel, slope %1").arg(slope), {-1.75f, 0.25f, float(height)},
            unit({1, 0, -slope}), p, w, h});
    }
    // Exactly parallel: in the plane and above it. No hit, no division by zero.
    cases.push_back({"parallel, above (miss)", {0, 0, 1}, {1, 0, 0}, p, w, h});
    cases.push_back({"parallel, in the plane (miss)", {-3, 0, 0}, {1, 0, 0}, p, w, h});
    // Edges and corners belong to the plane: aimed at them exactly (inputs whose products
    // are exact, so the exact u, v are 0 or 1 and the float ones must be too).
    cases.push_back({"edge u = 0", {-2, 0.5f, 3}, {0, 0, -1}, p, w, h});
    cases.push_back({"edge u = 1", {2, -1, 3}, {0, 0, -1}, p, w, h});
    cases.push_back({"edge v = 0", {0.25f, -2, 3}, {0, 0, -1}, p, w, h});
    cases.push_back({"edge v = 1", {1.5f, 2, 3}, {0, 0, -1}, p, w, h});
    cases.push_back({"corner (0, 0)", {-2, -2, 1}, {0, 0, -1}, p, w, h});
    cases.push_back({"corner (1, 1)", {2, 2, 1}, {0, 0, -1}, p, w, h});
    cases.push_back(
        {"corner (1, 0), oblique", {2, -7, 3}, {0, 0.5f, -1} /* not unit: exact in binary */, {-2, -5.5f, 0}, w, h});
    cases.push_back({"just outside edge u = 1 (miss)", {2.0001f, 0, 3}, {0, 0, -1}, p, w, h});
    cases.push_back({"plane behind the ray (miss)", {0, 0, 3}, {0, 0, 1}, p, w, h});
    // A floor seen at grazing angles far away: t ~ 1e3, cosine ~ 1e-3.
    cases.push_back({"floor at grazing angle, t ~ 1500", {0, 0, 1.5f}, unit({1, 0.3, -1e-3}), {-5000, -5000, 0},
        {10000, 0, 0}, {0, 10000, 0}});
    return cases;
}

// ---- refraction cases ----------------------------------------------------------------------

struct RefractionCase {
    QString name;
    glm::vec3 incident;
    glm::vec3 normal; // facing the incident side
    float eta;
    // Near the critical angle cos(theta_t) = sqrt(1 - sin^2) turns rounding of sin^2 of
    // eps into sqrt(eps): the rows say so and are bounded accordingly.
    bool nearCritical = false;
    // Leaving glass of a high index (eta << 1) a little inside its critical angle, so the
    // refracted ray grazes the surface: cos^2(theta_t) = 1 - |T_t|^2 is small and T_t, the
    // tangential part v + cos(theta_i) n over eta, carries the rounding of unit vectors
    // scaled by 1/eta. The rows are bounded by that conditioning (grazingExitBounds).
    bool grazingExit = false;
};

struct ExactRefraction {
    bool total = false; // total internal reflection
    Real kr = 1;
    Real kt = 0; // from the transmission amplitudes: kr + kt = 1 checks the formulas
    Real cosI = 0;
    Real cosT = 0;
    RVec t {0};
};

// The unpolarised Fresnel reflectance (rs^2 + rp^2)/2 for the given cosines.
Real fresnelReflectance(Real cosI, Real cosT, Real eta)
{
    const Real rs = (cosI - eta * cosT) / (cosI + eta * cosT);
    const Real rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    return (rs * rs + rp * rp) / 2;
}

ExactRefraction exactRefraction(const RefractionCase &c)
{
    const RVec v = exact(c.incident), n = exact(c.normal);
    const Real eta = c.eta;
    const Real cosI = -glm::dot(n, v);
    // sin^2(theta_t) for the inputs as they are, which are a rounding away from unit length:
    // for eta >= 1 (1 - cos^2)/eta^2 (the difference as a product, no cancellation), where
    // that rounding moves cos^2(theta_t) by no more than its own size; for eta < 1 the
    // squared length of the refracted ray's tangential part (v + cos_i n)/eta, since there
    // 1 - cos_i^2 would be off by that rounding, which near normal incidence is all of sin^2,
    // magnified by 1/eta^2.
    const RVec tangentialT = (v + cosI * n) / eta;
    const Real sin2T = eta >= 1 ? (1 - cosI) * (1 + cosI) / (eta * eta) : glm::dot(tangentialT, tangentialT);
    ExactRefraction e;
    if (sin2T >= 1) {
        e.total = true;
        return e;
    }
    const Real cosT = std::sqrt((1 - std::sqrt(sin2T)) * (1 + std::sqrt(sin2T)));
    e.kr = fresnelReflectance(cosI, cosT, eta);
    // Transmitted power: (eta cos_t / cos_i) (ts^2 + tp^2) / 2.
    const Real ts = 2 * cosI / (cosI + eta * cosT);
    const Real tp = 2 * cosI / (eta * cosI + cosT);
    e.kt = eta * cosT / cosI * (ts * ts + tp * tp) / 2;
    e.cosI = cosI;
    e.cosT = cosT;
    // The tangential part of v scaled by 1/eta, the normal part cos_t: Snell exactly.
    e.t = glm::normalize(tangentialT - cosT * n);
    return e;
}

Real angleBetween(const RVec &a, const RVec &b)
{
    // atan2(|a x b|, a.b): accurate for tiny angles, unlike acos.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The bounds of a grazingExit case. cos^2(theta_t) = 1 - |T_t|^2 is known to 8 eps / eta:
// each of T_t's three components v + cos_i n cancels unit-size terms to at most sin_i, so
// carries a rounding of 1 (eps), scaled by 1/eta; squared, 2 sqrt(3) eps / eta at most, and
// doubled for the few roundings more (cos_i's own error moves T_t along n, second order).
// Then what such an error in cos^2(theta_t) does to kr and to the refracted direction (its
// angle moves with cos_t, plus T_t's own direction error): the largest change over that
// range, worked out in long double; where the range reaches 0 the ray may be reflected whole.
struct GrazingExitBounds {
    double kr;
    double angle;
};

GrazingExitBounds grazingExitBounds(const ExactRefraction &e, Real eta, double eps)
{
    const Real cos2TError = 8 * eps / eta;
    const Real cos2T = e.cosT * e.cosT;
    const Real lowCosT = std::sqrt(std::max(cos2T - cos2TError, Real(0)));
    const Real highCosT = std::sqrt(std::min(cos2T + cos2TError, Real(1)));
    const Real lowKr = lowCosT > 0 ? fresnelReflectance(e.cosI, lowCosT, eta) : Real(1);
    const Real highKr = fresnelReflectance(e.cosI, highCosT, eta);
    return {double(std::max(std::abs(lowKr - e.kr), std::abs(highKr - e.kr))),
        double(std::max(e.cosT - lowCosT, highCosT - e.cosT) + cos2TError)};
}

RefractionCase incidence(const QString &name, double thetaDegrees, float eta)
{
    const double a = thetaDegrees * M_PI / 180.0;
    return {name, toFloat({std::sin(a), 0.0, -std::cos(a)}), {0, 0, 1}, eta};
}

std::vector<RefractionCase> refractionCases()
{
    std::vector<RefractionCase> cases;
    // Normal incidence: kr = ((1 - eta)/(1 + eta))^2, the ray goes straight on.
    for (float eta : {1.5f, 1.0f / 1.5f, 2.4f, 1.33f})
        cases.push_back(incidence(QStringLiteral("normal incidence, eta %1").arg(eta), 0.0, eta));
    // Generic angles, both ways through glass.
    for (double theta : {15.0, 45.0, 56.31, 75.0, 89.0, 89.99})
        cases.push_back(incidence(QStringLiteral("eta 1.5, %1 deg").arg(theta), theta, 1.5f));
    for (double theta : {20.0, 40.0})
        cases.push_back(incidence(QStringLiteral("eta 1/1.5, %1 deg").arg(theta), theta, 1.0f / 1.5f));
    // The critical angle of eta = 1/1.5 (leaving glass), and one float step either side:
    // cos_i = sqrt(1 - eta^2) as the float nearest it, one below (TIR), one above.
    {
        const float eta = 1.0f / 1.5f;
        const float critical = static_cast<float>(std::sqrt(1.0L - Real(eta) * Real(eta)));
        const struct {
            const char *what;
            float cosI;
        } steps[] = {{"critical angle", critical}, {"critical - 1 ulp (TIR)", std::nextafter(critical, 0.0f)},
            {"critical + 1 ulp", std::nextafter(critical, 1.0f)}};
        for (const auto &step : steps) {
            const float sinI = static_cast<float>(std::sqrt(1.0L - Real(step.cosI) * Real(step.cosI)));
            RefractionCase c {
                QStringLiteral("eta 1/1.5, %1").arg(step.what), {sinI, 0, -step.cosI}, {0, 0, 1}, eta, true};
            cases.push_back(c);
        }
    }
    // Beyond it: total internal reflection, kr = 1, no NaN.
    for (double theta : {45.0, 70.0, 90.0})
        cases.push_back(incidence(QStringLiteral("eta 1/1.5, %1 deg (TIR)").arg(theta), theta, 1.0f / 1.5f));
    // eta = 1: nothing changes, kr = 0.
    for (double theta : {0.0, 30.0, 80.0, 89.9})
        cases.push_back(incidence(QStringLiteral("eta 1, %1 deg").arg(theta), theta, 1.0f));
    // Very small and very large eta. Small: only near-normal rays escape TIR and their
    // direction is the tangential part scaled by 1/eta; large: t hugs -N, kr -> 1.
    for (float eta : {1e-3f, 1e-6f, 1e-12f, 1e-20f}) {
        cases.push_back(incidence(QStringLiteral("eta %1, normal incidence").arg(eta), 0.0, eta));
        cases.push_back(incidence(QStringLiteral("eta %1, 0.5 eta rad").arg(eta), 0.5 * eta * 180.0 / M_PI, eta));
        cases.push_back(incidence(QStringLiteral("eta %1, 30 deg (TIR)").arg(eta), 30.0, eta));
    }
    for (float eta : {1e3f, 1e6f, 1e12f, 1e20f}) {
        cases.push_back(incidence(QStringLiteral("eta %1, normal incidence").arg(eta), 0.0, eta));
        cases.push_back(incidence(QStringLiteral("eta %1, 60 deg").arg(eta), 60.0, eta));
        cases.push_back(incidence(QStringLiteral("eta %1, 89.9 deg").arg(eta), 89.9, eta));
    }
    // Leaving glass of a high index a little inside its critical angle (sin i = eta cos a),
    // the refracted ray a above the surface: what a ray that entered a huge glass sphere at
    // a grazing angle a does on its far side (the same angle, by the sphere's symmetry).
    // cos i is then 1 - (eta cos a)^2 / 2, within a fraction of an ulp of 1 for eta = 1/170.
    // Axis-aligned (T_t's sum exact), turned to an arbitrary orientation, and the very ray
    // of tests/data/differential/grazing_glass_ground_eta_170.json (pixel (27, 11), leaving
    // 0.85 deg above the ground): cos^2(theta_t) 2.2e-4, which 1 - cos^2(theta_i) in float
    // had at 9.2e-4 (kr 0.73 for 0.59).
    for (float eta : {1.0f / 170.0f, 1e-3f}) {
        for (double exitDegrees : {0.85, 5.0}) {
            const double theta = std::asin(double(eta) * std::cos(exitDegrees * M_PI / 180.0));
            RefractionCase axisAligned = incidence(
                QStringLiteral("eta %1, leaving %2 deg above").arg(eta).arg(exitDegrees), theta * 180.0 / M_PI, eta);
            axisAligned.grazingExit = true;
            cases.push_back(axisAligned);
            const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
            const glm::dvec3 tangent = glm::normalize(glm::cross(n, glm::dvec3(1.0, 0.0, 0.0)));
            RefractionCase turned {QStringLiteral("eta %1, leaving %2 deg above, turned").arg(eta).arg(exitDegrees),
                toFloat(std::sin(theta) * tangent - std::cos(theta) * n), toFloat(n), eta};
            turned.grazingExit = true;
            cases.push_back(turned);
        }
    }
    {
        RefractionCase finding {QStringLiteral("eta 1/170, grazing_glass_ground exit"),
            {0.00275730155f, -0.999996185f, -0.000201683157f}, {-0.0086178109f, 0.999962807f, -0.000296378101f},
            1.0f / 170.0f};
        finding.grazingExit = true;
        cases.push_back(finding);
    }
    // An arbitrary orientation, so no component is exactly 0.
    {
        const glm::dvec3 n = glm::normalize(glm::dvec3(0.3, -0.5, 0.8));
        const glm::dvec3 v = glm::normalize(glm::dvec3(-0.6, 0.9, -0.4));
        cases.push_back({"eta 1.5, arbitrary orientation", toFloat(v), toFloat(n), 1.5f});
        cases.push_back({"eta 1/1.5, arbitrary orientation", toFloat(v), toFloat(n), 1.0f / 1.5f});
    }
    return cases;
}

GpuCase gpuCase(Kernel kernel, std::initializer_list<glm::vec4> values)
{
    GpuCase c;
    c.kernel.x = kernel;
    int i = 0;
    for (const glm::vec4 &v : values)
        c.v[i++] = v;
    return c;
}

// A sphere's anchor as the renderer packs it (the camera at the origin): from the float
// centre and radius the kernel is given, in double, then rounded.
glm::vec4 anchorOf(const glm::vec3 &center, float radius)
{
    return glm::vec4(glm::vec3(sphereAnchor(glm::dvec3(center), radius)), 0.0f);
}

glm::vec4 v4(const glm::vec3 &v, float w = 0.0f)
{
    return glm::vec4(v, w);
}

bool isFinite(const glm::vec4 &v)
{
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

// ---- box cases: the slab test -------------------------------------------------------------

struct BoxCase {
    QString name;
    glm::vec3 origin;
    glm::vec3 direction;
    glm::vec3 lo, hi;
    bool outcomeResolvable = true;
};

struct ExactBoxHit {
    bool hit = false;
    bool fromOutside = false;
    Real t = 0;
    Real cosine = 1;
    Real chord = 0; // leave - enter: 0 for a ray that only touches the box
    std::array<Real, 3> entry {}, exit {}; // where the ray enters and leaves each slab
    std::array<bool, 3> moves {}; // the direction has a component along the axis
};

// The slab test in long double on the float inputs: the nearest t > 0 where the ray is in
// all three closed slabs. A ray in a face's plane is inside that slab (faces include
// their edges).
ExactBoxHit exactBoxHit(const BoxCase &b)
{
    ExactBoxHit e;
    Real enter = -INFINITY, leave = INFINITY;
    int enterAxis = 0, leaveAxis = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const Real o = b.origin[axis], d = b.direction[axis], lo = b.lo[axis], hi = b.hi[axis];
        e.moves[axis] = d != 0;
        if (!e.moves[axis]) {
            if (o < lo || o > hi)
                return {};
            continue;
        }
        e.entry[axis] = std::min((lo - o) / d, (hi - o) / d);
        e.exit[axis] = std::max((lo - o) / d, (hi - o) / d);
        if (e.entry[axis] > enter) {
            enter = e.entry[axis];
            enterAxis = axis;
        }
        if (e.exit[axis] < leave) {
            leave = e.exit[axis];
            leaveAxis = axis;
        }
    }
    if (leave < enter || !(leave > 0))
        return {};
    e.hit = true;
    e.fromOutside = enter > 0;
    e.t = e.fromOutside ? enter : leave;
    e.chord = leave - std::max(enter, Real(0));
    const int axis = e.fromOutside ? enterAxis : leaveAxis;
    e.cosine = std::abs(Real(b.direction[axis])) / glm::length(exact(b.direction));
    return e;
}

// Whether the hit lies on face (numbered as rt::boxFaces: 0 -X, 1 +X, ... 5 +Z) to within
// `bound` along the ray: at an edge or a corner, two or three faces do.
bool hitIsOnFace(const BoxCase &b, const ExactBoxHit &e, int face, double bound)
{
    const int axis = face / 2;
    if (face < 0 || face > 5 || !e.moves[axis])
        return false;
    const bool positive = e.fromOutside ? b.direction[axis] < 0 : b.direction[axis] > 0;
    const Real t = e.fromOutside ? e.entry[axis] : e.exit[axis];
    return positive == (face % 2 == 1) && std::abs(double(t - e.t)) <= bound;
}

double boxBound(const BoxCase &b, const ExactBoxHit &e, double eps)
{
    const glm::dvec3 o(b.origin), lo(b.lo), hi(b.hi);
    const double scale
        = std::max({glm::length(o - lo), glm::length(o - hi), glm::length(hi - lo), static_cast<double>(e.t)});
    const glm::dvec3 hit = o + static_cast<double>(e.t) * glm::dvec3(b.direction);
    return distanceBound(scale, hit, static_cast<double>(e.cosine), eps);
}

// The reference meets a box as its six faces (rt::boxFaces) through intersectPlane.
std::optional<double> referenceBoxHit(const BoxCase &b)
{
    std::optional<double> nearest;
    for (const Plane &face : boxFaces(Box {glm::dvec3(b.lo), glm::dvec3(b.hi), 0, {}})) {
        const std::optional<reference::PlaneHit> hit = reference::intersectPlane(
            {glm::dvec3(b.origin), glm::dvec3(b.direction)}, face.point, face.width, face.height);
        if (hit && (!nearest || hit->t < *nearest))
            nearest = hit->t;
    }
    return nearest;
}

std::vector<BoxCase> boxCases()
{
    const glm::vec3 lo(-1.25f, -0.5f, -3.0f), hi(0.75f, 1.5f, -1.0f);
    std::vector<BoxCase> cases = {
        {"head-on +Z, two zero components", {-0.25f, 0.5f, 5}, {0, 0, -1}, lo, hi},
        {"negative zero components", {-0.25f, 0.5f, 5}, {-0.0f, -0.0f, -1}, lo, hi},
        {"oblique into -X", {-6, 0.7f, -1.7f}, unit({1, 0.1, -0.05}), lo, hi},
        {"oblique into +X", {7, 0.2f, -2.5f}, unit({-1, 0.05, 0.04}), lo, hi},
        {"oblique into -Y from below", {0, -7, -2}, unit({0.03, 1, -0.04}), lo, hi},
        {"oblique into +Y from above", {0.1f, 6, -2.2f}, unit({-0.05, -1, 0.02}), lo, hi},
        {"oblique into -Z from behind", {-0.3f, 0.4f, -9}, unit({0.02, -0.01, 1}), lo, hi},
        {"from inside, out through +Y", {-0.25f, 0.5f, -2}, unit({0.1, 1, 0.2}), lo, hi},
        {"from inside, out through -Z, axis-aligned", {-0.25f, 0.5f, -2}, {0, 0, -1}, lo, hi},
        // A ray in a face's plane only touches the box (its surface, never its inside):
        // hit or miss are both right, a hit must be at the right distance.
        {"in the -X face's plane, along it", {-1.25f, 0.5f, 5}, {0, 0, -1}, lo, hi, false},
        {"in the +Y face's plane, along it", {-0.25f, 1.5f, 5}, {0, 0, -1}, lo, hi, false},
        {"parallel to +Y, 1 ulp inside its slab", {-0.25f, std::nextafter(1.5f, 0.0f), 5}, {0, 0, -1}, lo, hi},
        {"parallel to +Y, 1 ulp outside (miss)", {-0.25f, std::nextafter(1.5f, 2.0f), 5}, {0, 0, -1}, lo, hi},
        {"parallel, far outside (miss)", {-0.25f, 3, 5}, {0, 0, -1}, lo, hi},
        {"on the +Z face, heading in", {-0.25f, 0.5f, -1}, {0, 0, -1}, lo, hi},
        {"on the +Z face, heading out (miss)", {-0.25f, 0.5f, -1}, {0, 0, 1}, lo, hi},
        {"box behind the ray (miss)", {-0.25f, 0.5f, 5}, {0, 0, 1}, lo, hi},
        {"grazing +Y, slope 1e-2", {-0.25f, 1.57f, 5}, unit({0, -1e-2, -1}), lo, hi},
        {"grazing +Y, slope 1e-4", {-0.25f, 1.5007f, 5}, unit({0, -1e-4, -1}), lo, hi},
        {"at the corner (+X +Y +Z)", {3, 4, 2}, unit(glm::dvec3(hi) - glm::dvec3(3, 4, 2)), lo, hi},
        {"at the edge of +X and +Z", {3, 0.7f, 2}, unit(glm::dvec3(0.75, 0.5, -1) - glm::dvec3(3, 0.7, 2)), lo, hi},
        {"from 400 away", {300, 200, 200}, unit(glm::dvec3(-0.25, 0.5, -2) - glm::dvec3(300, 200, 200)), lo, hi},
        {"box 1e-3 at 1e3", {0, 0.0004f, 0.0003f},
            unit(glm::dvec3(1000.0005, 0.0005, 0.0005) - glm::dvec3(0, 0.0004, 0.0003)), {1000, 0, 0},
            {1000.001f, 0.001f, 0.001f}},
        {"ground box 1e4 wide, 30 deg down", {0, 0.5f, 0}, unit({0, -0.5, 0.866}), {-1e4f, -1e4f, -1e4f},
            {1e4f, -1, 1e4f}},
        {"inside a box 1e4 wide", {1, 2, 3}, unit({0.3, -0.2, 0.9}), {-1e4f, -1e4f, -1e4f}, {1e4f, 1e4f, 1e4f}},
    };
    return cases;
}

// ---- the hierarchy's node test ------------------------------------------------------------

// Whether the ray's segment t in [0, limit] meets the closed box, in long double on the
// float inputs, and by how much (the segment's length inside, 0 when it only touches:
// then either answer is right, since packHierarchy widens every node's bounds).
struct ExactBoundsHit {
    bool entered = false;
    Real inside = 0;
    // Runs in a face's plane: the slab test sees t = 0 * 1e30 at that slab's end, and may
    // answer either way. Harmless for the hierarchy: packHierarchy widens each node by
    // 2^-20 of its size, so no object inside comes near its planes.
    bool inFacePlane = false;
};

ExactBoundsHit exactBoundsHit(const BoxCase &b, float limit)
{
    Real enter = 0, leave = INFINITY;
    bool inFacePlane = false;
    for (int axis = 0; axis < 3; ++axis) {
        const Real o = b.origin[axis], d = b.direction[axis], lo = b.lo[axis], hi = b.hi[axis];
        if (d == 0) {
            if (o < lo || o > hi)
                return {};
            inFacePlane = inFacePlane || o == lo || o == hi;
            continue;
        }
        enter = std::max(enter, std::min((lo - o) / d, (hi - o) / d));
        leave = std::min(leave, std::max((lo - o) / d, (hi - o) / d));
    }
    leave = std::min(leave, static_cast<Real>(limit));
    return {enter <= leave, leave - enter, inFacePlane};
}

// ---- texel lookups: skybox and textures -------------------------------------------------

// A texel value that tells texels apart: r by column, g by row, b by image.
glm::vec3 texelValue(int column, int row, int width, int height, int image)
{
    return {(column + 0.5f) / width, (row + 0.5f) / height, (image + 1.0f) / 8.0f};
}

Image texelImage(int width, int height, int image)
{
    Image out(width, height);
    for (int r = 0; r < height; ++r)
        for (int c = 0; c < width; ++c)
            out.set(c, r, texelValue(c, r, width, height, image));
    return out;
}

void appendTexels(std::vector<glm::vec4> &texels, const Image &image)
{
    for (int r = 0; r < image.height; ++r)
        for (int c = 0; c < image.width; ++c)
            texels.emplace_back(image.at(c, r), 1.0f);
}

double maxChannelError(const glm::vec4 &shader, const glm::dvec3 &reference)
{
    return std::max(
        {std::abs(shader.x - reference.x), std::abs(shader.y - reference.y), std::abs(shader.z - reference.z)});
}

// ---- triangle cases: the watertight test ---------------------------------------------------

struct TriangleCase {
    QString name;
    glm::vec3 origin;
    glm::vec3 direction;
    std::array<glm::vec3, 3> vertices;
    // Where the exact answer lies on an edge or a corner (to float rounding of the ray),
    // either outcome is right for one triangle alone; the watertightness test judges the pair.
    bool outcomeResolvable = true;
};

struct ExactTriangleHit {
    bool hit = false;
    Real t = 0;
    std::array<Real, 3> barycentric {};
    // How much rounding of the edge functions can move the barycentrics: the sum of the
    // magnitudes of their products over their sum (1 for a ray head-on, large grazing).
    Real condition = 1;
    Real scale = 0; // the largest |vertex - origin|
    Real edge = 0; // the longest edge
    Real projectedArea = 0; // |n.D|: twice the area the ray sees
};

// The line O + tD and the float triangle in long double: the plane's normal n, t from
// n.(a - O) / n.D, the barycentrics as the signed areas of (P, edge) over n.n. A zero
// normal (a degenerate triangle) or a line in the plane is no hit; edges and corners are in.
ExactTriangleHit exactTriangleHit(const TriangleCase &c)
{
    const RVec o = exact(c.origin), d = exact(c.direction);
    const RVec a = exact(c.vertices[0]), b = exact(c.vertices[1]), v2 = exact(c.vertices[2]);
    ExactTriangleHit e;
    e.scale = std::max({glm::length(a - o), glm::length(b - o), glm::length(v2 - o)});
    const RVec n = glm::cross(b - a, v2 - a);
    const Real nn = glm::dot(n, n);
    const Real nd = glm::dot(n, d);
    if (nn == 0 || nd == 0)
        return e;
    e.t = glm::dot(n, a - o) / nd;
    const RVec p = o + e.t * d;
    e.barycentric = {glm::dot(glm::cross(b - p, v2 - p), n) / nn, glm::dot(glm::cross(v2 - p, a - p), n) / nn,
        glm::dot(glm::cross(a - p, b - p), n) / nn};
    // The edge functions' condition, in the frame the shader shears to: |n| |D| |e_i| over
    // |n.D| bounds each product's size against the determinant.
    e.condition = std::sqrt(nn) * glm::length(d) / std::abs(nd);
    e.edge = std::max({glm::length(b - a), glm::length(v2 - b), glm::length(a - v2)});
    e.projectedArea = std::abs(nd);
    e.hit = e.t > 0 && e.barycentric[0] >= 0 && e.barycentric[1] >= 0 && e.barycentric[2] >= 0;
    return e;
}

// Distance and barycentric bounds. The sheared vertices are within a few eps of their
// distance from the origin (scale): so is the distance, moved by the condition (grazing
// rays see the triangle foreshortened); an edge function moves by that error times an edge
// (length `edge`), against twice the triangle's area as the ray sees it (|n.D|).
double triangleDistanceBound(const ExactTriangleHit &e, double eps)
{
    return 32.0 * eps * double(e.scale) * double(e.condition);
}

double triangleBarycentricBound(const ExactTriangleHit &e, double eps)
{
    return 32.0 * eps * double(e.scale) * double(e.edge) / double(e.projectedArea);
}

std::vector<TriangleCase> triangleCases()
{
    std::vector<TriangleCase> cases;
    const std::array<glm::vec3, 3> unitTriangle {glm::vec3(-1, -1, -2), glm::vec3(1, -1, -2), glm::vec3(0, 1, -2)};
    cases.push_back({"head-on, inside", {0, 0, 0}, {0, 0, -1}, unitTriangle});
    cases.push_back({"head-on, from behind (back face)", {0, 0, -4}, {0, 0, 1}, unitTriangle});
    cases.push_back({"oblique, inside", {3, 2, 1}, unit(glm::dvec3(-3.1, -2.2, -3)), unitTriangle});
    cases.push_back({"beside the triangle (miss)", {0, 0, 0}, unit(glm::dvec3(0.9, 0.5, -2)), unitTriangle});
    cases.push_back({"triangle behind the origin (miss)", {0, 0, -3}, {0, 0, -1}, unitTriangle});
    cases.push_back({"at the midpoint of an edge", {0, 0, 0}, unit(glm::dvec3(0, -1, -2)), unitTriangle, false});
    cases.push_back({"at a vertex", {0.5f, 0.25f, 0}, unit(glm::dvec3(-0.5, 0.75, -2)), unitTriangle, false});
    cases.push_back({"at a vertex, axis-aligned", {0, 1, 0}, {0, 0, -1}, unitTriangle, false});
    cases.push_back({"1e-3 inside an edge", {0, 0, 0}, unit(glm::dvec3(0, -0.999, -2)), unitTriangle});
    cases.push_back({"1e-3 outside an edge (miss)", {0, 0, 0}, unit(glm::dvec3(0, -1.001, -2)), unitTriangle});
    // Grazing: the ray meets the plane at 0.01 and 0.0001 rad.
    for (double angle : {1e-2, 1e-4}) {
        const glm::dvec3 target(0.1, -0.2, -2);
        const glm::dvec3 along = glm::normalize(glm::dvec3(1, 0.3, 0));
        const glm::dvec3 direction = std::cos(angle) * along - std::sin(angle) * glm::dvec3(0, 0, 1);
        cases.push_back({QStringLiteral("grazing at %1 rad").arg(angle), toFloat(target - 2.0 * direction),
            toFloat(direction), unitTriangle});
    }
    cases.push_back({"parallel, in the plane (miss)", {-3, 0, -2}, {1, 0, 0}, unitTriangle});
    cases.push_back({"parallel, beside the plane (miss)", {-3, 0, -1.5f}, {1, 0, 0}, unitTriangle});
    // Huge and tiny triangles far from the origin (camera-relative coordinates keep the
    // ones near the viewer small, but a far one is what it is).
    const glm::dvec3 far(3e4, -2e4, -5e4);
    const double hugeSide = 1e4, tinySide = 1e-2;
    for (const auto &[size, label] : {std::pair {hugeSide, "huge (1e4)"}, std::pair {tinySide, "tiny (1e-2)"}}) {
        const std::array<glm::vec3, 3> v {toFloat(far + size * glm::dvec3(-1, -1, 0.2)),
            toFloat(far + size * glm::dvec3(1, -0.5, -0.1)), toFloat(far + size * glm::dvec3(0.2, 1, 0))};
        const glm::dvec3 centroid = (glm::dvec3(v[0]) + glm::dvec3(v[1]) + glm::dvec3(v[2])) / 3.0;
        cases.push_back({QStringLiteral("%1 at 6e4, centroid").arg(label), {0, 0, 0}, unit(centroid), v});
        cases.push_back({QStringLiteral("%1 at 6e4, beside (miss)").arg(label), {0, 0, 0},
            unit(centroid + 3.0 * size * glm::dvec3(1, 0, 0)), v});
    }
    // Degenerate: the loader drops them, packTriangle collapses the ones float rounding
    // makes (to a repeated vertex): no hit and no NaN, wherever the ray goes.
    const std::array<glm::vec3, 3> repeated {glm::vec3(-1, -1, -2), glm::vec3(-1, -1, -2), glm::vec3(0, 1, -2)};
    const std::array<glm::vec3, 3> point {glm::vec3(0, 0, -2), glm::vec3(0, 0, -2), glm::vec3(0, 0, -2)};
    cases.push_back({"repeated vertex, at its segment", {0, 0, 0}, unit(glm::dvec3(-0.5, 0, -2)), repeated});
    cases.push_back({"repeated vertex, at the repeated one", {-1, -1, 0}, {0, 0, -1}, repeated});
    cases.push_back({"all three vertices equal, at them", {0, 0, 0}, {0, 0, -1}, point});
    const std::array<glm::vec3, 3> collinear {glm::vec3(-1, -1, -2), glm::vec3(0, 0, -2), glm::vec3(1, 1, -2)};
    cases.push_back({"collinear, beside the line", {0, 0, 0}, unit(glm::dvec3(0.5, -0.5, -2)), collinear});
    return cases;
}

} // namespace

class ShaderNumericsTest : public QObject {
    Q_OBJECT
    std::unique_ptr<ShaderHarness> m_harness;

private slots:
    void initTestCase()
    {
        // No GL is a broken machine, not a reason to skip: createHeadlessContext throws.
        m_harness = std::make_unique<ShaderHarness>();
        qInfo("GL: %s", m_harness->renderer().c_str());
    }

    void cleanupTestCase() { m_harness.reset(); }

    void sphereIntersectionMatchesExactArithmetic()
    {
        const std::vector<SphereCase> cases = sphereCases();
        std::vector<GpuCase> gpu;
        gpu.reserve(cases.size());
        for (const SphereCase &c : cases)
            gpu.push_back(gpuCase(
                SphereKernel, {v4(c.origin), v4(c.direction), v4(c.center, c.radius), anchorOf(c.center, c.radius)}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const SphereCase &c = cases[i];
            const ExactSphereHit e = exactSphereHit(c);
            const bool shaderHit = results[i].a.x != 0.0f;
            const std::optional<double> reference = reference::intersectSphere(
                {glm::dvec3(c.origin), glm::dvec3(c.direction)}, glm::dvec3(c.center), c.radius);
            QVERIFY2(isFinite(results[i].a), qPrintable(c.name));
            Row outcome {c.name, QStringLiteral("hit?"), e.hit ? 1.0 : 0.0, 0.0, 0.0, 0.0, 0.0, QString()};
            if (c.outcomeResolvable) {
                outcome.shaderError = shaderHit == e.hit ? 0.0 : wrongOutcome;
                outcome.referenceError = reference.has_value() == e.hit ? 0.0 : wrongOutcome;
            }
            rows.push_back(outcome);
            if (!e.hit)
                continue;
            Row distance {c.name, QStringLiteral("t"), double(e.t), 0.0, sphereBound(c, e, floatEps), 0.0,
                sphereBound(c, e, doubleEps), QStringLiteral("abs")};
            // A lost hit (unresolvable tangency) has no distance to judge.
            distance.shaderError = shaderHit ? std::abs(double(results[i].a.y - e.t)) : 0.0;
            distance.referenceError = reference ? std::abs(double(*reference - e.t)) : 0.0;
            rows.push_back(distance);
        }
        checkTable("line_sphere_intersection (shader, float) and intersectSphere (reference, double)", rows);
    }

    void planeIntersectionMatchesExactArithmetic()
    {
        const std::vector<PlaneCase> cases = planeCases();
        std::vector<GpuCase> gpu;
        for (const PlaneCase &c : cases) {
            const glm::vec3 normal = toFloat(glm::normalize(glm::cross(glm::dvec3(c.width), glm::dvec3(c.height))));
            gpu.push_back(gpuCase(
                PlaneKernel, {v4(c.origin), v4(c.direction), v4(c.point), v4(c.width), v4(c.height), v4(normal)}));
        }
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const PlaneCase &c = cases[i];
            const ExactPlaneHit e = exactPlaneHit(c);
            const bool shaderHit = results[i].a.x != 0.0f;
            const std::optional<reference::PlaneHit> reference
                = reference::intersectPlane({glm::dvec3(c.origin), glm::dvec3(c.direction)}, glm::dvec3(c.point),
                    glm::dvec3(c.width), glm::dvec3(c.height));
            QVERIFY2(isFinite(results[i].a), qPrintable(c.name));
            rows.push_back({c.name, QStringLiteral("hit?"), e.hit ? 1.0 : 0.0, shaderHit == e.hit ? 0.0 : wrongOutcome,
                0.0, reference.has_value() == e.hit ? 0.0 : wrongOutcome, 0.0, QString()});
            if (!e.hit || !shaderHit || !reference)
                continue;
            rows.push_back({c.name, QStringLiteral("t"), double(e.t), std::abs(double(results[i].a.y - e.t)),
                planeBound(c, e, floatEps), std::abs(double(reference->t - e.t)), planeBound(c, e, doubleEps),
                QStringLiteral("abs")});
        }
        checkTable("line_plane_intersection (shader, float) and intersectPlane (reference, double)", rows);
    }

    void refractionMatchesFresnelAndSnell()
    {
        const std::vector<RefractionCase> cases = refractionCases();
        std::vector<GpuCase> gpu;
        gpu.reserve(cases.size());
        for (const RefractionCase &c : cases)
            gpu.push_back(gpuCase(RefractionKernel, {v4(c.incident), v4(c.normal), glm::vec4(c.eta, 0, 0, 0)}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const RefractionCase &c = cases[i];
            const ExactRefraction e = exactRefraction(c);
            const GpuResult &r = results[i];
            const reference::Refraction ref
                = reference::refraction(glm::dvec3(c.incident), glm::dvec3(c.normal), static_cast<double>(c.eta));
            QVERIFY2(isFinite(r.a) && isFinite(r.b), qPrintable(c.name + QStringLiteral(": NaN or Inf")));
            QVERIFY2(std::isfinite(ref.kr) && (!ref.transmitted || std::isfinite(glm::length(*ref.transmitted))),
                qPrintable(c.name + QStringLiteral(": NaN or Inf in the reference")));
            // Whether a refracted ray is spawned: glsl.frag does where kr < 1. Exactly, there
            // is one unless TIR; where its share kt is below the rounding of kr (4 eps) a
            // tracer may round it away. Near the critical angle kr -> 1 continuously, so a
            // decision one rounding away costs only what the kr bound allows.
            const bool shaderRefracts = r.a.w < 1.0f;
            const auto outcome = [&](bool refracts, double eps) {
                const bool resolvable = !c.nearCritical && (e.total || e.kt > 4.0 * eps);
                return resolvable && refracts == e.total ? wrongOutcome : 0.0;
            };
            rows.push_back({c.name, QStringLiteral("refracts?"), e.total ? 0.0 : 1.0, outcome(shaderRefracts, floatEps),
                0.0, outcome(ref.transmitted.has_value(), doubleEps), 0.0, QString()});
            // kr: 16 ulps of 1 where the formula is well conditioned; near the critical
            // angle the sqrt(eps) of cos(theta_t) times kr's slope there; leaving a high
            // index at a grazing angle, what cos^2(theta_t)'s 8 eps / eta does to it.
            double krBound = c.nearCritical ? 8.0 * std::sqrt(floatEps) * (c.eta + 1.0 / c.eta) : 16.0 * floatEps;
            double refKrBound = c.nearCritical ? 8.0 * std::sqrt(doubleEps) * (c.eta + 1.0 / c.eta) : 16.0 * doubleEps;
            if (c.grazingExit) {
                krBound = grazingExitBounds(e, c.eta, floatEps).kr;
                refKrBound = grazingExitBounds(e, c.eta, doubleEps).kr;
            }
            rows.push_back({c.name, QStringLiteral("kr"), double(e.kr), std::abs(double(r.a.w - e.kr)), krBound,
                std::abs(double(ref.kr - e.kr)), refKrBound, QStringLiteral("abs"), 1.0});
            // kr + kt = 1: the shader's 1 - kr against the transmitted power from the
            // transmission amplitudes, an independent formula.
            // kr and 1 - kr are rounded at the scale of 1: their ulps are those of 1.
            rows.push_back({c.name, QStringLiteral("kt"), double(e.kt), std::abs(double(r.b.x - e.kt)), krBound,
                std::abs(double((1.0 - ref.kr) - e.kt)), refKrBound, QStringLiteral("abs"), 1.0});
            if (e.total || !shaderRefracts || !ref.transmitted)
                continue;
            // Direction: angle to the exact refracted ray. The tangential part is scaled by
            // 1/eta, so its rounding is too (well conditioned for eta >= 1); near the
            // critical angle the sqrt(eps) of cos(theta_t) again.
            const double scale = std::max(1.0, 1.0 / c.eta);
            const double angleBound = c.grazingExit ? grazingExitBounds(e, c.eta, floatEps).angle
                : c.nearCritical                    ? 8.0 * std::sqrt(floatEps) / c.eta
                                                    : 16.0 * floatEps * scale;
            const double refAngleBound = c.grazingExit ? grazingExitBounds(e, c.eta, doubleEps).angle
                : c.nearCritical                       ? 8.0 * std::sqrt(doubleEps) / c.eta
                                                       : 16.0 * doubleEps * scale;
            const RVec t(r.a.x, r.a.y, r.a.z);
            rows.push_back({c.name, QStringLiteral("t angle"), 0.0, double(angleBetween(t, e.t)), angleBound,
                double(angleBetween(RVec(*ref.transmitted), e.t)), refAngleBound, QStringLiteral("rad")});
            rows.push_back({c.name, QStringLiteral("|t| - 1"), 1.0, std::abs(double(glm::length(t)) - 1.0),
                4.0 * floatEps, std::abs(glm::length(*ref.transmitted) - 1.0), 4.0 * doubleEps, QStringLiteral("abs")});
        }
        checkTable("refraction (shader, float) and refraction (reference, double)", rows);
    }

    void boxEdgesLeaveNoCrack()
    {
        // Rays at the edges and corners of a box, where two or three faces meet at u or v = 0
        // or 1: wherever exact arithmetic on the float ray hits one of the faces, the tracer
        // hits the box too (on either side of an edge is as good). A crack would let a ray
        // through a closed box. The reference meets a box by its six faces as planes
        // (intersectPlane), and must hit wherever exact arithmetic does, touching rays
        // included. The shader meets it by the slab test (line_box_intersection): it must hit
        // every ray that passes through the box's inside (a chord longer than rounding, 16
        // eps of the distance); a ray that only touches an edge or a corner from outside has
        // leave = enter exactly, one rounding from a miss either way, and lets nothing through.
        const Box box {{-1.25, -0.5, -3.0}, {0.75, 1.5, -1.0}, 0, {}};
        const std::array<Plane, 6> faces = boxFaces(box);
        const glm::dvec3 lo = box.min, hi = box.max;
        std::vector<glm::dvec3> targets;
        for (int axis = 0; axis < 3; ++axis) {
            // The four edges along this axis, twenty points on each, the corners included.
            const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
            for (int corner = 0; corner < 4; ++corner)
                for (int k = 0; k <= 20; ++k) {
                    glm::dvec3 p;
                    p[axis] = lo[axis] + (hi[axis] - lo[axis]) * k / 20.0;
                    p[a1] = corner & 1 ? hi[a1] : lo[a1];
                    p[a2] = corner & 2 ? hi[a2] : lo[a2];
                    targets.push_back(p);
                }
        }
        std::mt19937 random(7); // fixed seed
        std::normal_distribution<double> gauss;
        const glm::dvec3 middle = 0.5 * (lo + hi);
        std::vector<PlaneCase> rays;
        for (double distance : {4.0, 400.0})
            for (const glm::dvec3 &target : targets)
                for (int k = 0; k < 16; ++k) {
                    // From near and far away (the box 2 units wide), on the outer side of the edge.
                    glm::dvec3 away = glm::normalize(target - middle)
                        + 0.5 * glm::dvec3(gauss(random), gauss(random), gauss(random));
                    const glm::dvec3 origin = target + distance * glm::normalize(away);
                    for (const Plane &face : faces)
                        rays.push_back({QString(), toFloat(origin), unit(target - origin), toFloat(face.point),
                            toFloat(face.width), toFloat(face.height)});
                }
        std::vector<GpuCase> gpu;
        for (std::size_t r = 0; r < rays.size(); r += 6)
            gpu.push_back(
                gpuCase(BoxKernel, {v4(rays[r].origin), v4(rays[r].direction), v4(toFloat(lo)), v4(toFloat(hi))}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        int exactHits = 0, touching = 0, shaderCracks = 0, referenceCracks = 0;
        for (std::size_t r = 0; r < rays.size(); r += 6) {
            bool exactHit = false, referenceHit = false;
            const bool shaderHit = results[r / 6].a.x != 0.0f;
            const ExactBoxHit slab
                = exactBoxHit({QString(), rays[r].origin, rays[r].direction, toFloat(lo), toFloat(hi)});
            const bool throughTheInside = slab.hit && double(slab.chord) > 16.0 * floatEps * double(slab.t);
            for (std::size_t f = r; f < r + 6; ++f) {
                const PlaneCase &c = rays[f];
                exactHit = exactHit || exactPlaneHit(c).hit;
                referenceHit = referenceHit
                    || reference::intersectPlane({glm::dvec3(c.origin), glm::dvec3(c.direction)}, glm::dvec3(c.point),
                        glm::dvec3(c.width), glm::dvec3(c.height));
            }
            exactHits += exactHit ? 1 : 0;
            touching += exactHit && !throughTheInside ? 1 : 0;
            shaderCracks += throughTheInside && !shaderHit ? 1 : 0;
            referenceCracks += exactHit && !referenceHit ? 1 : 0;
        }
        qInfo("%zu rays at box edges and corners, %d hitting the box in exact arithmetic, %d of them only touching it",
            rays.size() / 6, exactHits, touching);
        checkTable(
            "line_box_intersection, the slab test (shader), and intersectPlane over a box's six faces (reference)",
            {{QStringLiteral("rays through a crack between faces"), QStringLiteral("count"), 0.0, double(shaderCracks),
                0.0, double(referenceCracks), 0.0, QString()}});
    }

    void triangleIntersectionMatchesExactArithmetic()
    {
        // line_triangle_intersection (triangles.glsl), the watertight test of Woop, Benthin
        // and Wald: inside, outside, on edges and vertices, grazing, parallel, huge and tiny
        // far away, degenerate; the distance and the barycentric weights of every hit.
        const std::vector<TriangleCase> cases = triangleCases();
        std::vector<GpuCase> gpu;
        for (const TriangleCase &c : cases)
            gpu.push_back(gpuCase(TriangleKernel,
                {v4(c.origin), v4(c.direction), v4(c.vertices[0]), v4(c.vertices[1]), v4(c.vertices[2])}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const TriangleCase &c = cases[i];
            const ExactTriangleHit e = exactTriangleHit(c);
            const bool shaderHit = results[i].a.x != 0.0f;
            QVERIFY2(isFinite(results[i].a) && isFinite(results[i].b), qPrintable(c.name));
            rows.push_back({c.name, QStringLiteral("hit?"), e.hit ? 1.0 : 0.0,
                shaderHit == e.hit || !c.outcomeResolvable ? 0.0 : wrongOutcome, 0.0, 0.0, 0.0, QString()});
            if (!e.hit || !shaderHit)
                continue;
            rows.push_back({c.name, QStringLiteral("t"), double(e.t), std::abs(double(results[i].a.y - e.t)),
                triangleDistanceBound(e, floatEps), 0.0, 0.0, QStringLiteral("abs")});
            double barycentricError = 0.0;
            for (int k = 0; k < 3; ++k)
                barycentricError = std::max(barycentricError, std::abs(double(results[i].b[k] - e.barycentric[k])));
            rows.push_back({c.name, QStringLiteral("bary"), 0.0, barycentricError,
                triangleBarycentricBound(e, floatEps), 0.0, 0.0, QStringLiteral("abs")});
        }
        checkTable("line_triangle_intersection (shader, float, watertight) against long double (the reference's "
                   "triangles are tested by its own tests)",
            rows);
    }

    void closedMeshesLeaveNoCrack()
    {
        // Rays aimed at points on every edge (its two vertices and seven points between)
        // of closed meshes, from many directions outside and from inside: wherever exact
        // arithmetic on the float ray hits one of the triangles that share the point, the
        // shader hits one of them too. The meshes: an octahedron, an icosphere of 1 280
        // triangles, and that icosphere of radius 3 at 6e3 from the origin.
        struct Placed {
            const char *name;
            test::IndexedMesh mesh;
            double radius;
            glm::dvec3 center;
        };
        const std::vector<Placed> meshes = {{"octahedron", test::octahedron(), 1.0, {0.25, -0.5, -4}},
            {"icosphere (1280)", test::icosphere(3), 1.0, {0.0, 0.0, -3.0}},
            {"icosphere at 6e3", test::icosphere(3), 3.0, {4e3, -2e3, -4e3}}};
        std::mt19937 random(13); // fixed seed
        std::normal_distribution<double> gauss;
        int totalRays = 0, totalExact = 0, totalCracks = 0;
        for (const Placed &placed : meshes) {
            std::vector<glm::vec3> vertices;
            for (const glm::dvec3 &v : placed.mesh.vertices)
                vertices.push_back(toFloat(placed.center + placed.radius * v));
            // The triangles around each point: an edge's two, a vertex's whole fan.
            std::map<int, std::vector<int>> fans;
            std::map<std::pair<int, int>, std::vector<int>> edges;
            for (int t = 0; t < int(placed.mesh.triangles.size()); ++t) {
                const std::array<int, 3> &tri = placed.mesh.triangles[std::size_t(t)];
                for (int k = 0; k < 3; ++k) {
                    fans[tri[std::size_t(k)]].push_back(t);
                    const int a = tri[std::size_t(k)], b = tri[std::size_t((k + 1) % 3)];
                    edges[{std::min(a, b), std::max(a, b)}].push_back(t);
                }
            }
            struct Target {
                glm::dvec3 point;
                std::vector<int> triangles;
            };
            std::vector<Target> targets;
            for (const auto &[edge, sharing] : edges) {
                QCOMPARE(sharing.size(), std::size_t(2)); // closed: every edge has two triangles
                const glm::dvec3 a(vertices[std::size_t(edge.first)]), b(vertices[std::size_t(edge.second)]);
                for (int k = 1; k < 8; ++k)
                    targets.push_back({a + (b - a) * (k / 8.0), sharing});
            }
            for (const auto &[vertex, fan] : fans)
                targets.push_back({glm::dvec3(vertices[std::size_t(vertex)]), fan});
            std::vector<TriangleCase> rays; // one per (ray, triangle it might hit)
            std::vector<std::pair<std::size_t, std::size_t>> rayRanges;
            for (const Target &target : targets) {
                const glm::dvec3 outward = glm::normalize(target.point - placed.center);
                for (int k = 0; k < 12; ++k) {
                    glm::dvec3 origin;
                    if (k < 8) { // from outside, 2 to 20 radii away, entering the mesh
                        glm::dvec3 away;
                        do
                            away = glm::normalize(
                                outward + 0.6 * glm::dvec3(gauss(random), gauss(random), gauss(random)));
                        while (glm::dot(away, outward) < 0.3);
                        origin = target.point + placed.radius * (2.0 + 18.0 * (k / 7.0)) * away;
                    } else { // from inside, near the centre
                        origin = placed.center
                            + 0.3 * placed.radius * glm::dvec3(gauss(random), gauss(random), gauss(random)) / 3.0;
                    }
                    const std::size_t first = rays.size();
                    for (int t : target.triangles) {
                        const std::array<int, 3> &tri = placed.mesh.triangles[std::size_t(t)];
                        rays.push_back({QString(), toFloat(origin), unit(target.point - origin),
                            {vertices[std::size_t(tri[0])], vertices[std::size_t(tri[1])],
                                vertices[std::size_t(tri[2])]}});
                    }
                    rayRanges.push_back({first, rays.size()});
                }
            }
            std::vector<GpuCase> gpu;
            gpu.reserve(rays.size());
            for (const TriangleCase &c : rays)
                gpu.push_back(gpuCase(TriangleKernel,
                    {v4(c.origin), v4(c.direction), v4(c.vertices[0]), v4(c.vertices[1]), v4(c.vertices[2])}));
            const std::vector<GpuResult> results = m_harness->run(gpu);
            // A ray through the point goes into the (convex) mesh, or out of it, exactly when
            // every triangle around the point faces it the same way (n.D of one sign); where
            // they disagree the line only touches the mesh at a silhouette edge or vertex, one
            // rounding from a miss either way, and lets nothing through (as a box's edges:
            // boxEdgesLeaveNoCrack). Those are counted, not judged.
            int exactHits = 0, touching = 0, cracks = 0;
            for (const auto &[first, last] : rayRanges) {
                bool exactHit = false, shaderHit = false, facesIn = true, facesOut = true;
                for (std::size_t r = first; r < last; ++r) {
                    QVERIFY(isFinite(results[r].a) && isFinite(results[r].b));
                    const TriangleCase &c = rays[r];
                    exactHit = exactHit || exactTriangleHit(c).hit;
                    shaderHit = shaderHit || results[r].a.x != 0.0f;
                    const RVec n = glm::cross(
                        exact(c.vertices[1]) - exact(c.vertices[0]), exact(c.vertices[2]) - exact(c.vertices[0]));
                    const Real facing = glm::dot(n, exact(c.direction));
                    facesIn = facesIn && facing < 0;
                    facesOut = facesOut && facing > 0;
                }
                const bool throughTheInside = facesIn || facesOut;
                exactHits += exactHit ? 1 : 0;
                touching += exactHit && !throughTheInside ? 1 : 0;
                cracks += exactHit && throughTheInside && !shaderHit ? 1 : 0;
            }
            qInfo("%s: %zu triangles, %zu rays at %zu points on its edges and vertices (%zu ray-triangle tests), %d "
                  "hitting it in exact arithmetic, %d of them only touching it, %d through a crack",
                placed.name, placed.mesh.triangles.size(), rayRanges.size(), targets.size(), rays.size(), exactHits,
                touching, cracks);
            totalRays += int(rayRanges.size());
            totalExact += exactHits - touching;
            totalCracks += cracks;
        }
        qInfo("closed meshes: %d rays, %d going through the inside in exact arithmetic, %d cracks", totalRays,
            totalExact, totalCracks);
        // Most rays must go through the inside (else the test would test nothing).
        QVERIFY(totalExact > totalRays * 9 / 10);
        QCOMPARE(totalCracks, 0);
    }

    void boxSlabTestMatchesExactArithmetic()
    {
        // glsl.frag meets a box by the slab test (line_box_intersection in geometry.glsl,
        // with slab_inverse for zero direction components), not by six plane tests: from
        // outside and inside, along a face's plane, 1 ulp either side of a slab, from a
        // face, at grazing angles, at an edge and a corner, tiny and huge boxes far away.
        const std::vector<BoxCase> cases = boxCases();
        std::vector<GpuCase> gpu;
        gpu.reserve(cases.size());
        for (const BoxCase &c : cases)
            gpu.push_back(gpuCase(BoxKernel, {v4(c.origin), v4(c.direction), v4(c.lo), v4(c.hi)}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const BoxCase &c = cases[i];
            const ExactBoxHit e = exactBoxHit(c);
            const bool shaderHit = results[i].a.x != 0.0f;
            const std::optional<double> reference = referenceBoxHit(c);
            QVERIFY2(isFinite(results[i].a), qPrintable(c.name));
            rows.push_back({c.name, QStringLiteral("hit?"), e.hit ? 1.0 : 0.0,
                shaderHit == e.hit || !c.outcomeResolvable ? 0.0 : wrongOutcome, 0.0,
                reference.has_value() == e.hit || !c.outcomeResolvable ? 0.0 : wrongOutcome, 0.0, QString()});
            if (!e.hit || !shaderHit)
                continue;
            const double bound = boxBound(c, e, floatEps);
            rows.push_back({c.name, QStringLiteral("t"), double(e.t), std::abs(double(results[i].a.y - e.t)), bound,
                reference ? std::abs(double(*reference - e.t)) : 0.0, boxBound(c, e, doubleEps),
                QStringLiteral("abs")});
            // The face the shader names (its normal and texture coordinates follow from it).
            const int face = static_cast<int>(results[i].a.z);
            rows.push_back({c.name, QStringLiteral("face"), double(face),
                hitIsOnFace(c, e, face, bound) ? 0.0 : wrongOutcome, 0.0, 0.0, 0.0, QString()});
        }
        checkTable("line_box_intersection (shader, float, the slab test) and a box's six faces through "
                   "intersectPlane (reference, double)",
            rows);
    }

    void hierarchyNodeTestMatchesExactArithmetic()
    {
        // bounds_entered (boxes.glsl), the hierarchy's node test: the slab cases of
        // boxCases with no limit, with a limit before, at and past the box, and rays
        // parallel to a slab from on and beside its planes, with zero and negative-zero
        // components (slab_inverse turns them into 1e30: products overflow to infinity,
        // never 0 * inf), from origins 1e30 away.
        const float inf = INFINITY;
        const glm::vec3 lo(-1.25f, -0.5f, -3.0f), hi(0.75f, 1.5f, -1.0f);
        std::vector<std::pair<BoxCase, float>> cases;
        for (const BoxCase &c : boxCases())
            cases.push_back({c, inf});
        const std::vector<std::pair<BoxCase, float>> more = {
            {{"limit before the box (miss)", {-0.25f, 0.5f, 5}, {0, 0, -1}, lo, hi}, 5.9f},
            {{"limit just past the entry", {-0.25f, 0.5f, 5}, {0, 0, -1}, lo, hi}, 6.001f},
            {{"limit inside the box, origin inside", {-0.25f, 0.5f, -2}, {0, 0, -1}, lo, hi}, 1e-6f},
            {{"parallel to X, origin on the -Y plane", {-9, -0.5f, -2}, {1, 0, 0}, lo, hi}, inf},
            {{"parallel to X, -0 components, on the +Y plane", {-9, 1.5f, -2}, {1, -0.0f, -0.0f}, lo, hi}, inf},
            {{"parallel to Z, beside the box (miss)", {0.76f, 0.5f, 5}, {0, 0, -1}, lo, hi}, inf},
            {{"parallel to Z, 1 ulp inside +X", {std::nextafter(0.75f, 0.0f), 0.5f, 5}, {0, 0, -1}, lo, hi}, inf},
            {{"origin 1e30 away along -Z", {-0.25f, 0.5f, 1e30f}, {0, 0, -1}, lo, hi}, inf},
            {{"origin 1e30 away, parallel and beside (miss)", {-0.25f, 9.0f, 1e30f}, {0, 0, -1}, lo, hi}, inf},
            {{"origin on the +X face, heading away", {0.75f, 0.5f, -2}, {1, 0, 0}, lo, hi}, inf},
            {{"box behind, long limit (miss)", {-0.25f, 0.5f, 5}, {0, 0, 1}, lo, hi}, 1e30f},
        };
        cases.insert(cases.end(), more.begin(), more.end());
        std::vector<GpuCase> gpu;
        for (const auto &[c, limit] : cases)
            gpu.push_back(gpuCase(BoundsKernel, {v4(c.origin), v4(c.direction), v4(c.lo), v4(c.hi), glm::vec4(limit)}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            const auto &[c, limit] = cases[i];
            const ExactBoundsHit e = exactBoundsHit(c, limit);
            const bool entered = results[i].a.x != 0.0f;
            // Touching (no length inside) or running in a face's plane goes either way;
            // the node's widening covers both.
            const bool resolvable = !(e.entered && e.inside <= 0) && !e.inFacePlane;
            rows.push_back({c.name, QStringLiteral("entered?"), e.entered ? 1.0 : 0.0,
                entered == e.entered || !resolvable ? 0.0 : wrongOutcome, 0.0, 0.0, 0.0, QString()});
        }
        checkTable("bounds_entered (shader, float): the hierarchy's node test against long double", rows);
    }

    void skyboxLookupMatchesTheReference()
    {
        // sky_texels and bilinear_texels (texels.glsl) against the reference's skyboxLookup
        // on the same float directions and texels: every face's centre, ties between axes
        // (table 8.19's order: X, then Y, then Z), 1 ulp off a tie, face edges and corners
        // (clamped, not blended across faces), signed zeros, denormal and huge components,
        // and random directions. Faces of 4 texels a side, placed after 3 other texels.
        constexpr int side = 4, first = 3;
        CubeMap cube;
        std::vector<glm::vec4> texels(first, glm::vec4(9.0f));
        for (int f = 0; f < 6; ++f) {
            cube.faces[static_cast<std::size_t>(f)] = texelImage(side, side, f);
            appendTexels(texels, cube.faces[static_cast<std::size_t>(f)]);
        }
        m_harness->setTexels(texels);
        const float above1 = std::nextafter(1.0f, 2.0f);
        std::vector<std::pair<QString, glm::vec3>> directions = {
            {"+X", {1, 0, 0}},
            {"-X", {-1, 0, 0}},
            {"+Y", {0, 1, 0}},
            {"-Y", {0, -1, 0}},
            {"+Z", {0, 0, 1}},
            {"-Z", {0, 0, -1}},
            {"tie X = Y", {1, 1, 0}},
            {"tie -X = Y", {-1, 1, 0}},
            {"tie X = -Y", {1, -1, 0}},
            {"tie Y = Z", {0, 1, 1}},
            {"tie -Y = -Z", {0, -1, -1}},
            {"tie X = Z", {1, 0, 1}},
            {"tie X = -Z", {1, 0, -1}},
            {"tie X = Y = Z", {1, 1, 1}},
            {"tie -X = -Y = -Z", {-1, -1, -1}},
            {"tie X = Y = -Z", {1, 1, -1}},
            {"1 ulp past a tie, to Y", {1, above1, 0}},
            {"1 ulp past a tie, to Z", {0, 1, above1}},
            {"edge of +X toward +Y", {1, 0.999f, 0.3f}},
            {"corner of +Z", {0.9999f, -0.9999f, 1}},
            {"signed zeros, +Z", {-0.0f, -0.0f, 1}},
            {"signed zeros, -Z", {0.0f, -0.0f, -1}},
            {"signed zeros, +Y", {-0.0f, 1, -0.0f}},
            {"denormal components", {1, 1e-40f, -1e-40f}},
            {"huge components", {3e38f, 1e38f, -2e38f}},
            {"tiny, not unit", {1e-30f, 2e-30f, -3e-30f}},
        };
        // Texel centres of +Z, where the filter is exact in both.
        for (int k = 0; k < side; ++k) {
            const float sc = 2.0f * (k + 0.5f) / side - 1.0f;
            directions.push_back({QStringLiteral("+Z texel centre %1").arg(k), {sc, -sc, 1}});
        }
        std::mt19937 random(29); // fixed seed
        std::normal_distribution<double> gauss;
        for (int k = 0; k < 64; ++k)
            directions.push_back(
                {QStringLiteral("random %1").arg(k), unit({gauss(random), gauss(random), gauss(random)})});
        std::vector<GpuCase> gpu;
        gpu.reserve(directions.size());
        for (const auto &[name, d] : directions)
            gpu.push_back(gpuCase(SkyKernel, {v4(d), glm::vec4(first, side, 0, 0)}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        // Bilinear weights from (sc / ma + 1) / 2 * side - 0.5: a few roundings at the scale
        // of the side, times a texel step of at most 1 (b, the face, never blends).
        const double bound = 16.0 * floatEps * side;
        std::vector<Row> rows;
        for (std::size_t i = 0; i < directions.size(); ++i) {
            const glm::dvec3 expected = reference::skyboxLookup(cube, glm::dvec3(directions[i].second));
            QVERIFY2(isFinite(results[i].a), qPrintable(directions[i].first));
            rows.push_back({directions[i].first, QStringLiteral("colour"), expected.b,
                maxChannelError(results[i].a, expected), bound, 0.0, 0.0, QStringLiteral("abs")});
        }
        checkTable("sky_texels + bilinear_texels (shader, float) against skyboxLookup (reference, double)", rows);
    }

    void textureFilterMatchesTheReference()
    {
        // texture_texels and bilinear_texels (texels.glsl) against the reference's
        // textureLookup: texel centres, the image's edges and corners (repeat: the footprint
        // wraps), coordinates 1 ulp either side of 0 and 1, negative, far outside [0, 1], on
        // a 5 x 3 (not square), a 2 x 2 and a 1 x 1 texture, placed one after another.
        const std::array<Image, 3> images {texelImage(5, 3, 0), texelImage(2, 2, 1), texelImage(1, 1, 2)};
        std::vector<glm::vec4> texels;
        std::vector<glm::vec4> offsetSizes;
        for (const Image &image : images) {
            offsetSizes.emplace_back(static_cast<float>(texels.size()), image.width, image.height, 0);
            appendTexels(texels, image);
        }
        m_harness->setTexels(texels);
        const float below1 = std::nextafter(1.0f, 0.0f), above0 = std::nextafter(0.0f, 1.0f);
        std::vector<std::pair<QString, glm::vec2>> uvs = {
            {"(0, 0)", {0, 0}},
            {"(1, 1)", {1, 1}},
            {"(0, 1)", {0, 1}},
            {"(1, 0)", {1, 0}},
            {"(0.5, 0.5)", {0.5f, 0.5f}},
            {"u 1 ulp below 1", {below1, 0.5f}},
            {"v 1 ulp below 1", {0.5f, below1}},
            {"u 1 ulp above 0", {above0, 0.5f}},
            {"u 1 ulp below 0", {-above0, 0.5f}},
            {"v 1e-9 (1 - v rounds to 1)", {0.5f, 1e-9f}},
            {"u -0.0", {-0.0f, 0.25f}},
            {"negative (-0.25, -3.7)", {-0.25f, -3.7f}},
            {"outside (1.75, 2.125)", {1.75f, 2.125f}},
            {"far outside (1234.56, -987.65)", {1234.56f, -987.65f}},
        };
        for (int c = 0; c < 5; ++c)
            uvs.push_back({QStringLiteral("5x3 texel centre %1").arg(c), {(c + 0.5f) / 5, (c % 3 + 0.5f) / 3}});
        std::vector<GpuCase> gpu;
        std::vector<std::pair<QString, std::size_t>> rowsOf; // name, image
        for (std::size_t t = 0; t < images.size(); ++t)
            for (const auto &[name, uv] : uvs) {
                gpu.push_back(gpuCase(TextureKernel, {glm::vec4(uv, 0, 0), offsetSizes[t]}));
                rowsOf.push_back({QStringLiteral("%1x%2 %3").arg(images[t].width).arg(images[t].height).arg(name), t});
            }
        const std::vector<GpuResult> results = m_harness->run(gpu);
        std::vector<Row> rows;
        for (std::size_t i = 0; i < gpu.size(); ++i) {
            const Image &image = images[rowsOf[i].second];
            const glm::vec2 uv(gpu[i].v[0]);
            const glm::dvec3 expected = reference::textureLookup(image, {double(uv.x), double(uv.y)});
            // fract(u) * size - 0.5: a few roundings at the scale of the size, times a texel
            // step of at most 1.
            const double bound = 16.0 * floatEps * std::max(image.width, image.height);
            QVERIFY2(isFinite(results[i].a), qPrintable(rowsOf[i].first));
            rows.push_back({rowsOf[i].first, QStringLiteral("colour"), expected.r,
                maxChannelError(results[i].a, expected), bound, 0.0, 0.0, QStringLiteral("abs")});
        }
        checkTable("texture_texels + bilinear_texels (shader, float) against textureLookup (reference, double)", rows);
    }

    void reflectionIsUnitAndMirrored()
    {
        // Unit in, unit out, angle of incidence kept: at normal incidence, grazing, and in
        // an arbitrary orientation.
        std::mt19937 random(20240611); // fixed seed: the same directions every run
        std::normal_distribution<double> gauss;
        std::vector<std::pair<glm::vec3, glm::vec3>> pairs
            = {{{0, 0, -1}, {0, 0, 1}}, {unit({1, 0, -1e-4}), {0, 0, 1}}};
        for (int k = 0; k < 64; ++k) {
            const glm::dvec3 n = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
            glm::dvec3 v = glm::normalize(glm::dvec3(gauss(random), gauss(random), gauss(random)));
            if (glm::dot(v, n) > 0.0)
                v = -v;
            pairs.push_back({toFloat(v), toFloat(n)});
        }
        std::vector<GpuCase> gpu;
        gpu.reserve(pairs.size());
        for (const auto &[v, n] : pairs)
            gpu.push_back(gpuCase(ReflectionKernel, {v4(v), v4(n)}));
        const std::vector<GpuResult> results = m_harness->run(gpu);
        double worstAngle = 0.0, worstLength = 0.0, worstRefAngle = 0.0, worstRefLength = 0.0;
        for (std::size_t i = 0; i < pairs.size(); ++i) {
            const RVec v = exact(pairs[i].first), n = exact(pairs[i].second);
            const RVec expected = v - 2 * glm::dot(n, v) * n;
            const RVec got(results[i].a.x, results[i].a.y, results[i].a.z);
            const RVec ref(reference::reflect(glm::dvec3(pairs[i].first), glm::dvec3(pairs[i].second)));
            worstAngle = std::max(worstAngle, double(angleBetween(got, expected)));
            worstLength = std::max(worstLength, std::abs(double(glm::length(got) - glm::length(expected))));
            worstRefAngle = std::max(worstRefAngle, double(angleBetween(ref, expected)));
            worstRefLength = std::max(worstRefLength, std::abs(double(glm::length(ref) - glm::length(expected))));
        }
        checkTable("reflection (shader, float) and reflect (reference, double), worst of 66 directions",
            {{QStringLiteral("66 directions"), QStringLiteral("angle"), 0.0, worstAngle, 16.0 * floatEps, worstRefAngle,
                 16.0 * doubleEps, QStringLiteral("rad")},
                {QStringLiteral("66 directions"), QStringLiteral("|r| - |v|"), 1.0, worstLength, 8.0 * floatEps,
                    worstRefLength, 8.0 * doubleEps, QStringLiteral("abs")}});
    }

    void offsetRaysDoNotReintersectTheirSurface()
    {
        // pbrt's Reintersect test, on the shader's own functions: points on spheres of many
        // sizes (radius 1e-2 .. 1e4, the ground case with its centre 1e4 away, and the huge
        // grounds of the differential findings) and on planes, moved off by offset_from_surface
        // (with the sphere's min_offset) to the side a new ray travels into; rays leaving at
        // every angle down to grazing (1e-6 rad) never see their own surface again, and from
        // inside a sphere reach its far side, not the near one. A sphere's points are where
        // next_intersection puts a hit: re-projected onto the surface in float.
        struct Spawn {
            glm::vec3 point, normal, direction;
            glm::vec4 sphere; // centre, radius; radius 0 for a plane
            glm::vec3 planePoint, width, height;
            bool inward; // into the sphere: the far side must be hit
            double chord; // length of the chord along the direction, for inward rays
            float minOffset; // the surface's least offset (next_intersection's min_offset)
        };
        // Camera-relative: the ground's top at 1.5 below the viewer, the others nearby; then
        // the grounds of tests/data/differential/mirror_ground_radius_7627_sunset.json (the
        // viewer 5.1 above it, off its axis) and huge_glass_ground_from_inside.json (the viewer
        // inside, 110 below its top), where eps(P) alone is 1.5 and 0.1 ulps of R.
        const struct {
            double radius;
            glm::dvec3 center;
            double visible; // how far from the top the viewer sees (the spiral's extent)
        } spheres[] = {{1e-2, {3.0, -1e-2, 2.0}, 0.0}, {1.0, {3.0, -1.0, 2.0}, 0.0}, {1e2, {3.0, -1e2, 2.0}, 0.0},
            {1e4, {0.0, -1e4 - 1.5, 0.0}, 40.0},
            {7626.82765527153, {-5.491986165591792, -7631.945841808374, -1.471871922693927}, 30.0},
            {1.86e6, {549.2, -1859890.0, 799.2}, 400.0}};
        std::vector<Spawn> spawns;
        for (const auto &sp : spheres) {
            const double radius = sp.radius;
            const glm::dvec3 &center = sp.center;
            const glm::vec3 centerF = toFloat(center);
            for (int k = 0; k < 200; ++k) {
                // A golden-angle spiral of normals, restricted for a ground to what a viewer
                // can see of it (within `visible` of the top).
                const double cap = sp.visible > 0.0 ? 0.5 * (sp.visible / radius) * (sp.visible / radius) : 2.0;
                const double z = 1.0 - cap * (k + 0.5) / 200.0;
                const double phi = k * 2.399963229728653;
                const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
                const glm::dvec3 normal(s * std::cos(phi), z, s * std::sin(phi));
                const glm::vec3 hit = toFloat(center + radius * normal);
                const glm::vec3 point = centerF + float(radius) * glm::normalize(hit - centerF);
                const glm::dvec3 tangent = glm::normalize(glm::cross(normal, glm::dvec3(0.3, 0.5, 0.7)));
                const double tilt = k % 10 == 0 ? 1e-6 : (k % 10) * 0.17;
                const glm::dvec3 outward = glm::normalize(tangent + tilt * normal);
                const glm::dvec3 inward = glm::normalize(tangent - tilt * normal);
                const glm::vec4 sphere(centerF, float(radius));
                const auto minOffset = float(reference::sphereMinOffset(radius));
                spawns.push_back({point, toFloat(normal), toFloat(outward), sphere, {}, {}, {}, false, 0.0, minOffset});
                spawns.push_back({point, toFloat(-normal), toFloat(inward), sphere, {}, {}, {}, true,
                    2.0 * radius * glm::dot(inward, -normal), minOffset});
            }
        }
        // Planes: a floor 1.5 below the viewer and a tilted wall, points up to 60 away.
        const struct {
            glm::dvec3 point, width, height;
        } planes[] = {{{-50, -1.5, 50}, {100, 0, 0}, {0, 0, -100}}, {{-3, -2, -7}, {8, 0.5, 1}, {-0.5, 6, 2.5}}};
        for (const auto &pl : planes) {
            const glm::dvec3 normal = glm::normalize(glm::cross(pl.width, pl.height));
            for (int k = 0; k < 200; ++k) {
                const double u = (k * 0.6180339887498949) - std::floor(k * 0.6180339887498949);
                const double v = (k + 0.5) / 200.0;
                const glm::dvec3 point = pl.point + u * pl.width + v * pl.height;
                const glm::dvec3 tangent = glm::normalize(glm::cross(normal, glm::dvec3(0.3, 0.5, 0.7)));
                const double tilt = k % 10 == 0 ? 1e-6 : (k % 10) * 0.17;
                for (double side : {1.0, -1.0})
                    spawns.push_back({toFloat(point), toFloat(side * normal),
                        toFloat(glm::normalize(tangent + side * tilt * normal)), glm::vec4(0.0f), toFloat(pl.point),
                        toFloat(pl.width), toFloat(pl.height), false, 0.0, 0.0f});
            }
        }
        // First the offsets, on the GPU; then the spawned rays from there, on the GPU too.
        std::vector<GpuCase> offsets;
        offsets.reserve(spawns.size());
        for (const Spawn &s : spawns)
            offsets.push_back(gpuCase(OffsetKernel, {v4(s.point), v4(s.normal, s.minOffset)}));
        const std::vector<GpuResult> moved = m_harness->run(offsets);
        std::vector<GpuCase> rays;
        for (std::size_t i = 0; i < spawns.size(); ++i) {
            const Spawn &s = spawns[i];
            const glm::vec3 origin(moved[i].a);
            if (s.sphere.w > 0.0f)
                rays.push_back(gpuCase(
                    SphereKernel, {v4(origin), v4(s.direction), s.sphere, anchorOf(glm::vec3(s.sphere), s.sphere.w)}));
            else
                rays.push_back(gpuCase(PlaneKernel,
                    {v4(origin), v4(s.direction), v4(s.planePoint), v4(s.width), v4(s.height),
                        v4(toFloat(glm::normalize(glm::cross(glm::dvec3(s.width), glm::dvec3(s.height)))))}));
        }
        const std::vector<GpuResult> hits = m_harness->run(rays);
        int shaderReHits = 0, referenceReHits = 0, sphereRays = 0, planeRays = 0;
        double worstInwardRatio = HUGE_VAL, worstRefInwardRatio = HUGE_VAL;
        for (std::size_t i = 0; i < spawns.size(); ++i) {
            const Spawn &s = spawns[i];
            const bool hit = hits[i].a.x != 0.0f;
            const float t = hits[i].a.y;
            // The reference's own rule on the same point (its offset, its intersection).
            const glm::dvec3 refOrigin = reference::offsetRayOrigin(glm::dvec3(s.point), glm::dvec3(s.normal),
                glm::dvec3(s.direction), glm::dvec3(0.0), double(s.minOffset));
            const reference::Ray refRay {refOrigin, glm::dvec3(s.direction)};
            if (s.sphere.w > 0.0f) {
                ++sphereRays;
                const std::optional<double> ref
                    = reference::intersectSphere(refRay, glm::dvec3(glm::vec3(s.sphere)), s.sphere.w);
                if (s.inward) {
                    // The far side, not the near one: at least a quarter of the chord away (the
                    // offset shortens a grazing chord; a near-side re-hit is at ~eps / cos).
                    worstInwardRatio = std::min(worstInwardRatio, hit ? t / s.chord : 0.0);
                    worstRefInwardRatio = std::min(worstRefInwardRatio, ref ? *ref / s.chord : 0.0);
                } else {
                    shaderReHits += hit ? 1 : 0;
                    referenceReHits += ref ? 1 : 0;
                }
            } else {
                ++planeRays;
                const std::optional<reference::PlaneHit> ref = reference::intersectPlane(
                    refRay, glm::dvec3(s.planePoint), glm::dvec3(s.width), glm::dvec3(s.height));
                shaderReHits += hit ? 1 : 0;
                referenceReHits += ref ? 1 : 0;
                if (hit)
                    qInfo("re-hit: plane point (%g %g %g) normal (%g %g %g) t %g", s.point.x, s.point.y, s.point.z,
                        s.normal.x, s.normal.y, s.normal.z, t);
            }
        }
        qInfo("%d sphere and %d plane rays spawned", sphereRays, planeRays);
        checkTable("offset_from_surface + intersection (shader) and offsetRayOrigin + intersection (reference)",
            {{QStringLiteral("outward rays re-hitting their surface"), QStringLiteral("count"), 0.0,
                 double(shaderReHits), 0.0, double(referenceReHits), 0.0, QString()},
                {QStringLiteral("inward rays: 0.25 - t / chord"), QStringLiteral("far side"), 1.0,
                    std::max(0.0, 0.25 - worstInwardRatio), 0.0, std::max(0.0, 0.25 - worstRefInwardRatio), 0.0,
                    QString()}});
    }
};

QTEST_GUILESS_MAIN(ShaderNumericsTest)
#include "test_shader_numerics.moc"
