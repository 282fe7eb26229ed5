// Reading a scene file into a validated Scene, through Qt's JSON parser.
//
// Implements the scene format, docs/scene-format.md: a file that is not valid JSON, lacks a required key, has an
// unknown key (outside "extra" objects), a value of the wrong type or out of range, an unknown material or skybox, or a
// missing or bad image, or images over the scene's budget (limits::maxSceneTexels and the rest) is refused with one
// SceneError. Nothing of a refused scene is returned.
#pragma once

#include "scene/Scene.h"

#include <QByteArray>

#include <stdexcept>
#include <string>

namespace rt {

// One refusal: the file, the JSON path (e.g. "spheres[2].radius"; empty for the
// whole document), line and column for syntax errors (0 otherwise), and what is wrong.
// what() is the one-line message for the user, e.g.
//   "scenes/bad.json: spheres[2].radius: must be > 0, got -1"
//   "scenes/bad.json:3:15: JSON syntax error: missing comma"
class SceneError : public std::runtime_error {
public:
    SceneError(std::string file, std::string jsonPath, std::string problem, int line = 0, int column = 0);

    const std::string &file() const { return m_file; }
    const std::string &jsonPath() const { return m_jsonPath; }
    const std::string &problem() const { return m_problem; }
    int line() const { return m_line; }
    int column() const { return m_column; }

private:
    std::string m_file, m_jsonPath, m_problem;
    int m_line, m_column;
};

// Reads and validates the file at path; relative skybox and texture paths are
// resolved against the file's folder. Throws SceneError.
Scene loadSceneFile(const std::string &path);

// Validates JSON text already in memory (the built-in scene); fileName names it in
// messages, baseDir resolves relative skybox and texture paths. Throws SceneError.
Scene parseScene(const QByteArray &json, const std::string &fileName, const std::string &baseDir);

// The skybox a scene file's "skybox": value names (a folder relative to baseDir, else a
// bundled skybox), under the same rules and image budget as a scene load: the window's
// skybox key goes through here. Throws SceneError naming fileName and "skybox".
CubeMap loadSceneSkybox(const std::string &value, const std::string &fileName, const std::string &baseDir);

} // namespace rt
