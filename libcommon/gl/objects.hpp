#pragma once
// Move-only owners of GL object names: each deletes its object when it goes
// out of scope, so an exception between creation and use leaks nothing.
// They need a current context for their whole life.
#include <utility>

#include "gl/gl.hpp"

namespace ibl::gl {

template <class Traits>
class Object {
 public:
  Object() = default;  // owns nothing
  template <class... Args>
  static Object create(Args... args) {
    return Object(Traits::create(args...));
  }
  ~Object() { reset(); }
  Object(Object&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Object& operator=(Object&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_) Traits::destroy(id_);
    id_ = 0;
  }

 private:
  explicit Object(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

namespace traits {
struct Texture {
  static GLuint create() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct Framebuffer {
  static GLuint create() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct Renderbuffer {
  static GLuint create() {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct Buffer {
  static GLuint create() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArray {
  static GLuint create() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct Shader {
  static GLuint create(GLenum stage) { return glCreateShader(stage); }
  static void destroy(GLuint id) { glDeleteShader(id); }
};
struct Program {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
}  // namespace traits

using Texture = Object<traits::Texture>;
using Framebuffer = Object<traits::Framebuffer>;
using Renderbuffer = Object<traits::Renderbuffer>;
using Buffer = Object<traits::Buffer>;
using VertexArray = Object<traits::VertexArray>;
using Shader = Object<traits::Shader>;  // Shader::create(GL_FRAGMENT_SHADER)
using Program = Object<traits::Program>;

}  // namespace ibl::gl
