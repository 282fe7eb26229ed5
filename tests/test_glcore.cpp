// Tests for app/glcore, the GL layer the renderer, the numerics harness and bounce_demo
// share: entry points named when missing, GL errors by name, the framebuffer refused
// when incomplete, and the one readback's row order.
#include "context/HeadlessContext.h"
#include "glcore/Framebuffer.h"
#include "glcore/GlObjects.h"
#include "glcore/GlProgram.h"
#include "glcore/Readback.h"

#include <QtTest>

#include <memory>

using namespace rt;

namespace {

// A full-screen triangle whose colour is the pixel's row, counted from the bottom as GL
// counts it: red = gl_FragCoord.y (pixel centres 0.5, 1.5, ...).
const char *const rowVertexShader = R"(#version 450 core
void main()
{
    vec2 corner = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) << 1) - 1.0);
    gl_Position = vec4(corner, 0.0, 1.0);
}
)";
const char *const rowFragmentShader = R"(#version 450 core
out vec4 color;
void main()
{
    color = vec4(gl_FragCoord.y, gl_FragCoord.x, 0.25, 0.5);
}
)";

} // namespace

class GlCoreTest : public QObject {
    Q_OBJECT
    std::unique_ptr<HeadlessContext> m_context;
    std::unique_ptr<GlFunctions> m_gl;

private slots:
    void initTestCase()
    {
        m_context = createHeadlessContext(Backend::Egl, GlProfile::Core);
        m_gl = std::make_unique<GlFunctions>(m_context->resolver());
    }
    void cleanupTestCase()
    {
        m_gl.reset();
        m_context.reset();
    }

    void missingEntryPointsAreNamed()
    {
        const GlProcResolver real = m_context->resolver();
        const GlProcResolver lacking = [&](const char *name) -> GlProc {
            const std::string wanted(name);
            if (wanted == "glBlitFramebuffer" || wanted == "glTexBuffer")
                return nullptr;
            return real(name);
        };
        try {
            GlFunctions gl(lacking);
            QFAIL("a table with missing entry points was made");
        } catch (const GlError &e) {
            qInfo("%s", e.what());
            QVERIFY(std::string(e.what()).find("glTexBuffer, glBlitFramebuffer") != std::string::npos);
        }
    }

    void glErrorsAreReportedByName()
    {
        m_gl->glEnable(0xffff); // no such capability
        try {
            m_gl->check("enabling nothing");
            QFAIL("GL_INVALID_ENUM went unreported");
        } catch (const GlError &e) {
            qInfo("%s", e.what());
            QCOMPARE(std::string(e.what()), std::string("enabling nothing: GL_INVALID_ENUM"));
        }
        QCOMPARE(glErrorName(GL_OUT_OF_MEMORY), std::string("GL_OUT_OF_MEMORY"));
        QCOMPARE(glErrorName(7), std::string("GL error 7"));
    }

    void incompleteFramebufferIsRefused()
    {
        // A colour attachment without pixels is incomplete.
        QVERIFY_EXCEPTION_THROWN(Framebuffer(*m_gl, 0, 0, GL_RGBA32F), GlError);
        m_gl->glGetError(); // the next test starts with a clear error flag, whatever this left
    }

    void readbackPutsTheTopRowFirst()
    {
        const int width = 3, height = 4;
        const GlProgram program(*m_gl,
            {{GL_VERTEX_SHADER, rowVertexShader, "row.vert"}, {GL_FRAGMENT_SHADER, rowFragmentShader, "row.frag"}},
            "the row program");
        const GlVertexArray vertexArray(*m_gl);
        const Framebuffer target(*m_gl, width, height, GL_RGBA32F);
        m_gl->glViewport(0, 0, width, height);
        m_gl->glUseProgram(program.name());
        m_gl->glBindVertexArray(vertexArray.name());
        m_gl->glDrawArrays(GL_TRIANGLES, 0, 3);
        m_gl->check("drawing the rows");
        const Image image = readColorBuffer(*m_gl, width, height);
        QCOMPARE(image.width, width);
        QCOMPARE(image.height, height);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                const glm::vec3 c = image.at(x, y);
                // Image row 0 is the top: GL's row height - 1.
                QCOMPARE(c.r, static_cast<float>(height - 1 - y) + 0.5f);
                QCOMPARE(c.g, static_cast<float>(x) + 0.5f);
                QCOMPARE(c.b, 0.25f);
            }
        }
    }
};

QTEST_MAIN(GlCoreTest)
#include "test_glcore.moc"
