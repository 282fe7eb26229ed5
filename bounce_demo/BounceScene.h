// The bouncing-ball scene in the GLUT program's shape (design document §3.1, §3.2):
// display() draws a frame with drawScene() and drawGround(), KeyboardFunc() and
// SpecialKeyFunc() take the keys, TimerFunc() moves time on.
//
// It knows no window and no context: the GL calls go through the FixedFunctionGl
// table it is given, so the Qt window and the headless renderer draw the same frames.
// Input and time need no GL at all.
#pragma once

#include "FixedFunctionGl.h"
#include "SkyBox.h"
#include "SphereMesh.h"

#include "motion/BallPhysics.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace rt::bounce {

// GLUT's codes for the special keys SpecialKeyFunc() receives.
enum SpecialKey { GLUT_KEY_LEFT = 100, GLUT_KEY_UP = 101, GLUT_KEY_RIGHT = 102, GLUT_KEY_DOWN = 103 };

struct SceneOptions {
    int material = 0; // index into the tables, 0..4 (keys 1..5)
    float lightAngleDegrees = 0.0f; // the document's tht
    std::vector<std::string> skyboxFolders; // key s steps through them; none: black sky
    int skybox = 0; // index into skyboxFolders
    bool endless = true; // restitution 1; false: layout::dampedRestitution
};

// Every bundled skybox's folder (skyboxes/<name>), in bundledSkyboxNames() order.
std::vector<std::string> bundledSkyboxFolders();

class BounceScene {
public:
    // Throws std::invalid_argument for a material or skybox index out of range.
    explicit BounceScene(const SceneOptions &options);
    BounceScene(const BounceScene &) = delete;
    BounceScene &operator=(const BounceScene &) = delete;

    // GL side, with the context current. init() loads the chosen skybox and keeps `gl`
    // for the frames to come; it throws ImageError or GlError.
    void init(const FixedFunctionGl &gl);
    void release();
    // Draws one frame into the bound framebuffer, which needs depth and 8 stencil bits.
    // Loads the sky first when key s chose another one (throws as init() does).
    void display(int width, int height);

    // GLUT side. x, y are the mouse position, which GLUT passes and the demo ignores.
    // Space pauses and resumes, 1-5 choose the material, s the next skybox, e toggles
    // endless bouncing, r drops the ball again, Esc asks to quit.
    void KeyboardFunc(unsigned char key, int x, int y);
    // Left and right move the light along its circle by layout::lightStepDegrees.
    void SpecialKeyFunc(int key, int x, int y);
    // The timer callback: `elapsedSeconds` of wall time passed since the last call.
    // Simulated time advances by exactly that, unless paused.
    void TimerFunc(double elapsedSeconds);

    const motion::BallPhysics &ball() const { return m_ball; }
    glm::vec3 ballCentre() const;
    glm::vec3 lightPosition() const;
    int material() const { return m_mat; }
    float lightAngle() const { return m_tht; }
    bool paused() const { return m_paused; }
    bool endless() const { return m_endless; }
    bool quitRequested() const { return m_quitRequested; }
    // The folder of the sky key s has chosen (shown from the next frame on); empty: none.
    std::string skyboxFolder() const;

    // The camera: OpenGL's projection for width / height and the view of layout::eye.
    static glm::mat4 projectionMatrix(float aspect);
    static glm::mat4 viewMatrix();

private:
    void drawScene(); // the ball and the light, in world coordinates (§3.2 (3))
    void drawGround(); // the floor quad grid, lit, alpha 0.5 (§3.2 (3))
    void drawShadow(const glm::mat4 &view);
    void drawMesh(const SphereMesh &mesh);
    void placeBall();
    void placeLight();
    void loadChosenSkybox();

    std::vector<std::string> m_skyboxFolders;
    motion::BallPhysics m_ball;
    SphereMesh m_ballMesh;
    SphereMesh m_lightMesh;
    SkyBox m_skyBox;
    const FixedFunctionGl *m_gl = nullptr;

    int m_mat; // the document's mat: the chosen material
    float m_tht; // the document's tht: the light's angle on its circle, degrees
    int m_skybox; // the chosen entry of m_skyboxFolders
    bool m_paused = false;
    bool m_endless;
    bool m_quitRequested = false;
};

} // namespace rt::bounce
