// Owned GL object names: a buffer, texture, vertex array or renderbuffer is made with
// its owner and deleted when the owner goes, so no name outlives its object or leaks
// on an exception. Like every GL call, creation and deletion need the context that
// made the object current (owners are destroyed before their context).
#pragma once

#include "glcore/GlFunctions.h"

#include <utility>

namespace rt {

// One object of the kind that `create` (glGen*) makes and `destroy` (glDelete*)
// deletes, both members of GlFunctions. Moves, never copies; a default-constructed or
// moved-from one holds no object (name 0).
template<auto create, auto destroy> class GlObject {
public:
    GlObject() = default;
    explicit GlObject(const GlFunctions &gl)
        : m_gl(&gl)
    {
        (gl.*create)(1, &m_name);
    }
    ~GlObject() { reset(); }
    GlObject(GlObject &&other) noexcept
        : m_gl(std::exchange(other.m_gl, nullptr))
        , m_name(std::exchange(other.m_name, 0))
    {
    }
    GlObject &operator=(GlObject &&other) noexcept
    {
        if (this != &other) {
            reset();
            m_gl = std::exchange(other.m_gl, nullptr);
            m_name = std::exchange(other.m_name, 0);
        }
        return *this;
    }
    GlObject(const GlObject &) = delete;
    GlObject &operator=(const GlObject &) = delete;

    GLuint name() const { return m_name; }

    // Deletes the object now.
    void reset()
    {
        if (m_name)
            (m_gl->*destroy)(1, &m_name);
        m_gl = nullptr;
        m_name = 0;
    }

private:
    const GlFunctions *m_gl = nullptr;
    GLuint m_name = 0;
};

using GlBuffer = GlObject<&GlFunctions::glGenBuffers, &GlFunctions::glDeleteBuffers>;
using GlTexture = GlObject<&GlFunctions::glGenTextures, &GlFunctions::glDeleteTextures>;
using GlVertexArray = GlObject<&GlFunctions::glGenVertexArrays, &GlFunctions::glDeleteVertexArrays>;
using GlRenderbuffer = GlObject<&GlFunctions::glGenRenderbuffers, &GlFunctions::glDeleteRenderbuffers>;
using GlFramebufferName = GlObject<&GlFunctions::glGenFramebuffers, &GlFunctions::glDeleteFramebuffers>;

} // namespace rt
