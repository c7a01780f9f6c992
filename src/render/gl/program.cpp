#include "render/gl/program.h"

#include <sstream>

#include "render/gl/shader_contract.h"

namespace skin::render::gl {

std::string errorString() {
  switch (glGetError()) {
    case GL_NO_ERROR: return {};
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
  }
}

Result<std::string> expandIncludes(const std::string& name) {
  if (isGeneratedSource(name)) return generatedSource(name);
  const char* src = shaderSource(name);
  if (!src) return Error{"shaders/" + name + ": no such shader in the binary"};
  std::istringstream in(src);
  std::string out, line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.rfind("#include \"", 0) == 0) {
      std::string inc = line.substr(10, line.find('"', 10) - 10);
      auto body = expandIncludes(inc);
      if (!body) return Error{"shaders/" + name + ":" + std::to_string(lineNo) + ": " + body.error().message};
      out += *body;
      // Keep the driver's line numbers meaningful for the including file.
      out += "#line " + std::to_string(lineNo + 1) + "\n";
    } else {
      out += line + "\n";
    }
  }
  return out;
}

namespace {
// The driver's log of a shader or a program.
std::string infoLog(GLuint id, PFNGLGETSHADERIVPROC getIv, PFNGLGETSHADERINFOLOGPROC getLog) {
  GLint len = 0;
  getIv(id, GL_INFO_LOG_LENGTH, &len);
  std::string log(static_cast<size_t>(std::max(len, 1)), '\0');
  getLog(id, len, nullptr, log.data());
  return log;
}

Result<Shader> compile(GLenum type, const std::string& source, const std::string& label) {
  Shader s(glCreateShader(type));
  const char* text = source.c_str();
  glShaderSource(s.id(), 1, &text, nullptr);
  glCompileShader(s.id());
  GLint ok = 0;
  glGetShaderiv(s.id(), GL_COMPILE_STATUS, &ok);
  if (!ok) return Error{label + ": compile failed:\n" + infoLog(s.id(), glGetShaderiv, glGetShaderInfoLog)};
  return s;
}
}  // namespace

Result<Program> buildProgramFromSource(const std::string& vertex, const std::string& fragment,
                                       const std::vector<std::string>& feedbackVaryings, const std::string& label) {
  auto vs = compile(GL_VERTEX_SHADER, vertex, label);
  if (!vs) return vs.error();
  Result<Shader> fs = Shader();
  if (!fragment.empty()) {
    fs = compile(GL_FRAGMENT_SHADER, fragment, label);
    if (!fs) return fs.error();
  }
  Program p(glCreateProgram());
  glAttachShader(p.id(), vs->id());
  if (*fs) glAttachShader(p.id(), fs->id());
  if (!feedbackVaryings.empty()) {
    std::vector<const char*> names;
    for (const auto& v : feedbackVaryings) names.push_back(v.c_str());
    glTransformFeedbackVaryings(p.id(), static_cast<GLsizei>(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  }
  glLinkProgram(p.id());
  GLint ok = 0;
  glGetProgramiv(p.id(), GL_LINK_STATUS, &ok);
  if (!ok) return Error{label + ": link failed:\n" + infoLog(p.id(), glGetProgramiv, glGetProgramInfoLog)};
  return p;
}

namespace {
// The contract's #defines go right after the #version line, which must come first.
Result<std::string> withDefines(const std::string& name) {
  auto text = expandIncludes(name);
  if (!text) return text.error();
  const size_t eol = text->rfind("#version", 0) == 0 ? text->find('\n') : std::string::npos;
  if (eol == std::string::npos) return Error{"shaders/" + name + ": the first line must be #version"};
  return text->substr(0, eol + 1) + shaderDefines() + "#line 2\n" + text->substr(eol + 1);
}
}  // namespace

Result<Program> buildProgram(const ProgramSpec& spec) {
  auto vs = withDefines(spec.vertex);
  if (!vs) return vs.error();
  std::string fs;
  if (!spec.fragment.empty()) {
    auto f = withDefines(spec.fragment);
    if (!f) return f.error();
    fs = std::move(*f);
  }
  return buildProgramFromSource(*vs, fs, spec.feedbackVaryings,
                                "shaders/" + spec.vertex + (spec.fragment.empty() ? "" : " + " + spec.fragment));
}

}  // namespace skin::render::gl
