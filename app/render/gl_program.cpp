#include "render/gl_program.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace render {
namespace {

bool readText(const std::filesystem::path& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  out = buffer.str();
  return true;
}

std::string glslVersion() {
  const GLubyte* text = glGetString(GL_SHADING_LANGUAGE_VERSION);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "unknown";
}

// Compiles one stage into `shader`; on failure `shader` is 0 and the Status says the file, the GLSL version and the
// driver log.
engine::Status compile(GLenum stage, const std::string& source, const std::string& file, GLuint& shader) {
  shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return engine::Status::success();
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(length > 1 ? length : 1), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  glDeleteShader(shader);
  shader = 0;
  return engine::Status::failure("", "shader " + file + " failed to compile (GLSL #version 330 core, driver GLSL " +
                                         glslVersion() + "):\n" + log.c_str());
}

} // namespace

GlProgram::~GlProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

engine::Status GlProgram::load(const std::filesystem::path& dir, const std::string& vertex_stem,
                               const std::string& fragment_stem, const std::vector<std::string>& prelude,
                               const std::vector<const char*>& feedback) {
  auto fail = [&](const std::string& message) {
    std::fprintf(stderr, "mocapblend-studio: error: %s\n", message.c_str());
    return engine::Status::failure("", message);
  };
  const std::filesystem::path vert_file = dir / (vertex_stem + ".vert");
  const std::filesystem::path frag_file = dir / (fragment_stem + ".frag");
  std::string vert_source, frag_source;
  if (!readText(vert_file, vert_source)) return fail("cannot read shader " + vert_file.string());
  if (!readText(frag_file, frag_source)) return fail("cannot read shader " + frag_file.string());
  // The prelude goes after the #version line, which must stay first.
  if (!prelude.empty()) {
    std::string inserted;
    for (const std::string& name : prelude) {
      std::string text;
      if (!readText(dir / name, text)) return fail("cannot read shader " + (dir / name).string());
      inserted += text + "\n";
    }
    const size_t line_end = vert_source.find('\n');
    vert_source.insert(line_end == std::string::npos ? vert_source.size() : line_end + 1, inserted);
  }

  GLuint vs = 0, fs = 0;
  if (engine::Status s = compile(GL_VERTEX_SHADER, vert_source, vert_file.string(), vs); !s) return fail(s.message);
  if (engine::Status s = compile(GL_FRAGMENT_SHADER, frag_source, frag_file.string(), fs); !s) {
    glDeleteShader(vs);
    return fail(s.message);
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  if (!feedback.empty())
    glTransformFeedbackVaryings(program, static_cast<GLsizei>(feedback.size()), feedback.data(),
                                GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 1 ? length : 1), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    return fail("program " + vertex_stem + " failed to link (GLSL #version 330 core, driver GLSL " + glslVersion() +
                "):\n" + log.c_str());
  }
  if (program_ != 0) glDeleteProgram(program_);
  program_ = program;
  return engine::Status::success();
}

} // namespace render
