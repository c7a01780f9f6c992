#pragma once
// Move-only owners of GL object names: no copies, deleted when the owner goes. They assume the
// context that made them is current when they die (the renderer outlives none of them).
#include <string>
#include <utility>

#include "render/gl/gl.h"

namespace skin::render::gl {

template <void (*Delete)(GLuint)>
class Name {
 public:
  Name() = default;
  explicit Name(GLuint id) : id_(id) {}
  Name(Name&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Name& operator=(Name&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Name(const Name&) = delete;
  Name& operator=(const Name&) = delete;
  ~Name() { reset(); }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace detail {
inline void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void deleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void deleteProgram(GLuint id) { glDeleteProgram(id); }
inline void deleteShader(GLuint id) { glDeleteShader(id); }
inline void deleteQuery(GLuint id) { glDeleteQueries(1, &id); }
}  // namespace detail

using Buffer = Name<detail::deleteBuffer>;
using VertexArray = Name<detail::deleteVertexArray>;
using Texture = Name<detail::deleteTexture>;
using Framebuffer = Name<detail::deleteFramebuffer>;
using Renderbuffer = Name<detail::deleteRenderbuffer>;
using Program = Name<detail::deleteProgram>;
using Shader = Name<detail::deleteShader>;
using Query = Name<detail::deleteQuery>;

namespace detail {
inline GLuint generated(PFNGLGENBUFFERSPROC generate) {  // every glGen* has this signature
  GLuint id = 0;
  generate(1, &id);
  return id;
}
}  // namespace detail

inline Buffer makeBuffer() { return Buffer(detail::generated(glGenBuffers)); }
inline VertexArray makeVertexArray() { return VertexArray(detail::generated(glGenVertexArrays)); }
inline Texture makeTexture() { return Texture(detail::generated(glGenTextures)); }
inline Framebuffer makeFramebuffer() { return Framebuffer(detail::generated(glGenFramebuffers)); }
inline Renderbuffer makeRenderbuffer() { return Renderbuffer(detail::generated(glGenRenderbuffers)); }

// The first GL error since the last call, as text ("GL_INVALID_OPERATION"), or empty.
std::string errorString();

}  // namespace skin::render::gl
