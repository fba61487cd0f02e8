#include "render/gl_program.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <string>

#include "render/render_error.hpp"

namespace crater::render {

namespace {

// Throws `failure` + GL's log if `object` (a shader or a program, with its
// query, log and delete calls) did not reach `status`, deleting it first.
template <class Query, class Log, class Delete>
void require(GLuint object, GLenum status, Query query, Log log_of, Delete remove, const std::string& failure) {
  GLint ok = GL_FALSE;
  query(object, status, &ok);
  if (ok == GL_TRUE) return;
  char log[2048] = {};
  log_of(object, sizeof log, nullptr, log);
  remove(object);
  throw RenderError(failure + log);
}

GLuint compile(GLenum type, const char* source, const std::string& what) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  require(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader,
          what + ": cannot compile its " + (type == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader: ");
  return shader;
}

}  // namespace

unsigned link_program(const char* vertex, const char* fragment, const std::string& what) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, what);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment, what);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  require(program, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram, what + ": cannot link: ");
  return program;
}

}  // namespace crater::render
