#pragma once
// GlProgram: a linked vertex + fragment shader program read from the shader folder.
#include <epoxy/gl.h>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/status.h"

namespace render {

class GlProgram {
public:
  GlProgram() = default;
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  // Reads <dir>/<vertex_stem>.vert and <dir>/<fragment_stem>.frag, inserts the prelude files (e.g. blend.glsl) after
  // each vertex shader's #version line, compiles and links. On failure prints the shader's file name, the GLSL
  // version and the driver log to stderr (like imgui_impl_opengl3's CheckShader) and returns them.
  // @param[in] dir            shader folder (shaderDirectory())
  // @param[in] vertex_stem    file stem of the vertex stage; the program's name
  // @param[in] fragment_stem  file stem of the fragment stage
  // @param[in] prelude        files in `dir` prepended to the vertex stage, in order
  // @param[in] feedback       vertex outputs to capture with transform feedback (interleaved), or none
  // @return ok when the program linked, else a Status with the message printed (which names the shader file or the
  //         program, so the Status has no separate file)
  engine::Status load(const std::filesystem::path& dir, const std::string& vertex_stem,
                      const std::string& fragment_stem, const std::vector<std::string>& prelude = {},
                      const std::vector<const char*>& feedback = {});

  GLuint id() const { return program_; }
  bool valid() const { return program_ != 0; }
  // Location of a uniform (-1 if the driver optimized it away: setting it is then a no-op, as GL defines).
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

private:
  GLuint program_ = 0;
};

} // namespace render
