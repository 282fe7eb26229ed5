#include "BounceScene.h"

#include "Materials.h"
#include "SceneLayout.h"

#include "skybox/SkyboxLoader.h"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include <cmath>
#include <stdexcept>

namespace rt::bounce {

namespace {

motion::BallParams ballParams(bool endless)
{
    return {layout::ballRadius, layout::gravity, endless ? 1.0 : layout::dampedRestitution};
}

motion::BallPhysics droppedBall(bool endless)
{
    return motion::BallPhysics(ballParams(endless), layout::dropHeight);
}

// Projects points from the point light at L onto the floor plane y = 0:
// M = (n . L) I - L n^T with n = (0, 1, 0, 0), so M P = L.y P - P.y L, which lies on
// y = 0 and, divided by its w = L.y - P.y, is where the ray from L through P meets it.
glm::mat4 floorShadowMatrix(const glm::vec3 &light)
{
    const glm::vec4 l(light, 1.0f);
    const glm::vec4 n(0.0f, 1.0f, 0.0f, 0.0f);
    return glm::dot(n, l) * glm::mat4(1.0f) - glm::outerProduct(l, n);
}

constexpr float noEmission[4] = {0.0f, 0.0f, 0.0f, 1.0f};
constexpr float black[4] = {0.0f, 0.0f, 0.0f, 1.0f};

} // namespace

std::vector<std::string> bundledSkyboxFolders()
{
    std::vector<std::string> folders;
    for (const std::string &name : bundledSkyboxNames()) {
        if (const auto folder = findSkyboxFolder(name, bundledSkyboxRoot()))
            folders.push_back(*folder);
    }
    return folders;
}

BounceScene::BounceScene(const SceneOptions &options)
    : m_skyboxFolders(options.skyboxFolders)
    , m_ball(droppedBall(options.endless))
    , m_ballMesh(makeSphereMesh(1.0f, layout::ballUSteps, layout::ballVSteps))
    , m_lightMesh(makeSphereMesh(1.0f, layout::lightUSteps, layout::lightVSteps))
    , m_mat(options.material)
    , m_tht(options.lightAngleDegrees)
    , m_skybox(options.skybox)
    , m_endless(options.endless)
{
    if (m_mat < 0 || m_mat >= materialCount)
        throw std::invalid_argument(
            "material index " + std::to_string(m_mat) + " is not in 0.." + std::to_string(materialCount - 1));
    if (!m_skyboxFolders.empty() && (m_skybox < 0 || m_skybox >= static_cast<int>(m_skyboxFolders.size())))
        throw std::invalid_argument("skybox index " + std::to_string(m_skybox) + " is out of range");
}

glm::vec3 BounceScene::ballCentre() const
{
    return {0.0f, static_cast<float>(m_ball.height()), 0.0f};
}

glm::vec3 BounceScene::lightPosition() const
{
    return layout::lightPosition(m_tht);
}

std::string BounceScene::skyboxFolder() const
{
    return m_skyboxFolders.empty() ? std::string() : m_skyboxFolders[static_cast<std::size_t>(m_skybox)];
}

glm::mat4 BounceScene::projectionMatrix(float aspect)
{
    return glm::perspective(glm::radians(layout::fovyDegrees), aspect, layout::zNear, layout::zFar);
}

glm::mat4 BounceScene::viewMatrix()
{
    return glm::lookAt(layout::eye, layout::target, layout::up);
}

void BounceScene::KeyboardFunc(unsigned char key, int, int)
{
    switch (key) {
    case ' ':
        m_paused = !m_paused;
        break;
    case '1':
    case '2':
    case '3':
    case '4':
    case '5':
        m_mat = key - '1';
        break;
    case 's':
        if (!m_skyboxFolders.empty())
            m_skybox = (m_skybox + 1) % static_cast<int>(m_skyboxFolders.size());
        break;
    case 'e':
        m_endless = !m_endless;
        m_ball.setRestitution(ballParams(m_endless).restitution);
        break;
    case 'r':
        m_ball = droppedBall(m_endless);
        break;
    case 27: // Esc
        m_quitRequested = true;
        break;
    default:
        break;
    }
}

void BounceScene::SpecialKeyFunc(int key, int, int)
{
    if (key == GLUT_KEY_LEFT)
        m_tht -= layout::lightStepDegrees;
    else if (key == GLUT_KEY_RIGHT)
        m_tht += layout::lightStepDegrees;
    m_tht = std::fmod(m_tht + 360.0f, 360.0f);
}

void BounceScene::TimerFunc(double elapsedSeconds)
{
    if (!m_paused)
        m_ball.advance(elapsedSeconds);
}

void BounceScene::init(const FixedFunctionGl &gl)
{
    m_gl = &gl;
    loadChosenSkybox();
}

void BounceScene::release()
{
    m_skyBox.release();
    m_gl = nullptr;
}

void BounceScene::loadChosenSkybox()
{
    const std::string folder = skyboxFolder();
    if (folder.empty())
        m_skyBox.release();
    else if (folder != m_skyBox.folder())
        m_skyBox.init(*m_gl, folder);
}

void BounceScene::drawMesh(const SphereMesh &mesh)
{
    const FixedFunctionGl &gl = *m_gl;
    auto vertex = [&](int i) {
        gl.glNormal3fv(&mesh.normals[static_cast<std::size_t>(i)].x);
        gl.glVertex3fv(&mesh.positions[static_cast<std::size_t>(i)].x);
    };
    gl.glBegin(GL_TRIANGLES);
    for (const auto &triangle : mesh.poleTriangles) {
        for (int i : triangle)
            vertex(i);
    }
    gl.glEnd();
    gl.glBegin(GL_QUADS);
    for (const auto &quad : mesh.bandQuads) {
        for (int i : quad)
            vertex(i);
    }
    gl.glEnd();
}

// GL_POSITION is taken through the current modelview: called under the view it places
// the light, called under the mirrored view it places the light's reflection.
void BounceScene::placeLight()
{
    const glm::vec4 position(lightPosition(), 1.0f);
    m_gl->glLightfv(GL_LIGHT0, GL_POSITION, glm::value_ptr(position));
}

// The model transforms of §2.1 for the ball: moved to where the physics has it (§2.3),
// the mesh's poles turned from the document's z axis onto the world's vertical y axis,
// the unit mesh scaled to the ball's radius (GL_NORMALIZE keeps the normals unit).
void BounceScene::placeBall()
{
    const glm::vec3 centre = ballCentre();
    const float radius = static_cast<float>(layout::ballRadius);
    m_gl->glTranslatef(centre.x, centre.y, centre.z);
    m_gl->glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    m_gl->glScalef(radius, radius, radius);
}

void BounceScene::drawScene()
{
    const FixedFunctionGl &gl = *m_gl;
    gl.glEnable(GL_LIGHTING);

    gl.glMaterialfv(GL_FRONT, GL_AMBIENT, m_amb[m_mat]);
    gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, m_diff[m_mat]);
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, m_spec[m_mat]);
    gl.glMaterialfv(GL_FRONT, GL_SHININESS, m_shinn[m_mat]);
    gl.glMaterialfv(GL_FRONT, GL_EMISSION, noEmission);
    gl.glPushMatrix();
    placeBall();
    drawMesh(m_ballMesh);
    gl.glPopMatrix();

    // The light: white by its emission alone (§3.1), unaffected by the lighting.
    gl.glMaterialfv(GL_FRONT, GL_AMBIENT, black);
    gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, black);
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, black);
    gl.glMaterialfv(GL_FRONT, GL_EMISSION, layout::lightEmission);
    const glm::vec3 light = lightPosition();
    gl.glPushMatrix();
    gl.glTranslatef(light.x, light.y, light.z);
    gl.glScalef(layout::lightBallRadius, layout::lightBallRadius, layout::lightBallRadius);
    drawMesh(m_lightMesh);
    gl.glPopMatrix();
    gl.glMaterialfv(GL_FRONT, GL_EMISSION, noEmission);
}

void BounceScene::drawGround()
{
    const FixedFunctionGl &gl = *m_gl;
    gl.glMaterialfv(GL_FRONT, GL_AMBIENT, layout::floorAmbient);
    gl.glMaterialfv(GL_FRONT, GL_DIFFUSE, layout::floorDiffuse);
    gl.glMaterialfv(GL_FRONT, GL_SPECULAR, black);
    gl.glMaterialfv(GL_FRONT, GL_EMISSION, noEmission);
    const float size = 2.0f * layout::floorHalfSize / layout::floorTiles;
    gl.glNormal3f(0.0f, 1.0f, 0.0f);
    gl.glBegin(GL_QUADS);
    for (int i = 0; i < layout::floorTiles; ++i) {
        for (int j = 0; j < layout::floorTiles; ++j) {
            const float x0 = -layout::floorHalfSize + i * size;
            const float z0 = -layout::floorHalfSize + j * size;
            // Counter-clockwise seen from above.
            gl.glVertex3f(x0, 0.0f, z0);
            gl.glVertex3f(x0, 0.0f, z0 + size);
            gl.glVertex3f(x0 + size, 0.0f, z0 + size);
            gl.glVertex3f(x0 + size, 0.0f, z0);
        }
    }
    gl.glEnd();
}

void BounceScene::drawShadow(const glm::mat4 &view)
{
    const FixedFunctionGl &gl = *m_gl;
    gl.glPushMatrix();
    gl.glLoadMatrixf(glm::value_ptr(view * floorShadowMatrix(lightPosition())));
    placeBall();
    gl.glColor4f(0.0f, 0.0f, 0.0f, layout::shadowAlpha);
    drawMesh(m_ballMesh);
    gl.glPopMatrix();
}

void BounceScene::display(int width, int height)
{
    if (!m_gl)
        throw std::logic_error("BounceScene::display before init");
    const FixedFunctionGl &gl = *m_gl;
    loadChosenSkybox();

    gl.glViewport(0, 0, width, height);
    gl.glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    gl.glClearDepth(1.0);
    gl.glClearStencil(0);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadMatrixf(glm::value_ptr(projectionMatrix(static_cast<float>(width) / static_cast<float>(height))));
    gl.glMatrixMode(GL_MODELVIEW);
    const glm::mat4 view = viewMatrix();

    // Fixed state of every pass: one positional light, lit by the local viewer (the
    // highlight sits where the eye sees it), smooth shading, unit normals after glScalef.
    gl.glShadeModel(GL_SMOOTH);
    gl.glEnable(GL_NORMALIZE);
    gl.glEnable(GL_LIGHT0);
    gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, layout::globalAmbient);
    gl.glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    gl.glLightfv(GL_LIGHT0, GL_AMBIENT, layout::lightAmbient);
    gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, layout::lightDiffuse);
    gl.glLightfv(GL_LIGHT0, GL_SPECULAR, layout::lightSpecular);
    gl.glDisable(GL_BLEND);
    gl.glDisable(GL_CULL_FACE);

    // 1. The sky, around the eye: the view's rotation without its translation.
    gl.glLoadMatrixf(glm::value_ptr(glm::mat4(glm::mat3(view))));
    m_skyBox.draw();

    // 2. The floor into the stencil buffer only (1 where it covers), to clip the
    //    reflection to it.
    gl.glLoadMatrixf(glm::value_ptr(view));
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glDepthMask(GL_FALSE);
    gl.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.glEnable(GL_STENCIL_TEST);
    gl.glStencilFunc(GL_ALWAYS, 1, 0xff);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    gl.glDisable(GL_LIGHTING);
    drawGround();
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.glDepthMask(GL_TRUE);

    // 3. The reflections of the ball and the light first (§3.1): the scene mirrored in
    //    y = 0, its light mirrored with it, only where the floor is. The mirror turns
    //    counter-clockwise faces clockwise.
    gl.glStencilFunc(GL_EQUAL, 1, 0xff);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.glPushMatrix();
    gl.glScalef(1.0f, -1.0f, 1.0f);
    placeLight();
    gl.glFrontFace(GL_CW);
    drawScene();
    gl.glFrontFace(GL_CCW);
    gl.glPopMatrix();
    gl.glDisable(GL_STENCIL_TEST);

    // 4. The ball and the light themselves.
    placeLight();
    drawScene();

    // 5. The floor last, translucent, blended over the reflections: drawn between the
    //    reflections and the ball, it would not be lit by the real light (§3.1).
    gl.glEnable(GL_LIGHTING);
    gl.glEnable(GL_BLEND);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    drawGround();

    // 6. The ball's shadow on the floor: black, blended once per pixel (the stencil goes
    //    from 1 to 2 where it is drawn), only on the floor, pulled in front of the floor's
    //    depth so it wins the tie, and hidden where the ball itself is in front.
    gl.glDisable(GL_LIGHTING);
    gl.glEnable(GL_STENCIL_TEST);
    gl.glStencilFunc(GL_EQUAL, 1, 0xff);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    gl.glEnable(GL_POLYGON_OFFSET_FILL);
    gl.glPolygonOffset(-1.0f, -1.0f);
    gl.glDepthMask(GL_FALSE);
    drawShadow(view);
    gl.glDepthMask(GL_TRUE);
    gl.glDisable(GL_POLYGON_OFFSET_FILL);
    gl.glDisable(GL_STENCIL_TEST);
    gl.glDisable(GL_BLEND);
    gl.check("drawing the bounce scene");
}

} // namespace rt::bounce
