#include "render/capture.h"

#include "render/gl/program.h"
#include "render/gl/shader_contract.h"

namespace skin::render {

Result<SkinCapture> SkinCapture::create() {
  auto p = gl::buildProgram({"capture.vert", "", {"tf_position", "tf_normal"}});
  if (!p) return p.error();
  SkinCapture c;
  c.program_ = std::move(*p);
  c.feedback_ = gl::makeBuffer();
  return c;
}

Status SkinCapture::capture(const GpuModel& gpu, const GpuDraw& draw, Method method, DeformedPrimitive& out) {
  if (draw.skin < 0) return Error{"capture: the draw is not skinned"};
  const size_t n = draw.vertexCount;
  glUseProgram(program_.id());
  gpu.joints(draw.skin).bind(program_.id(), 0);
  gl::Uniforms(program_.id()).set("u_method", gl::shaderMethodValue(method));
  gpu.bindMethodData(program_.id(), draw, {method});
  glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback_.id());
  glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, static_cast<GLsizeiptr>(n * 6 * sizeof(float)), nullptr, GL_STREAM_READ);
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback_.id());
  glEnable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(draw.vao.id());
  // Every vertex once, in accessor order, whatever the primitive's index list.
  glBeginTransformFeedback(GL_POINTS);
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  glEndTransformFeedback();
  glDisable(GL_RASTERIZER_DISCARD);
  glBindVertexArray(0);
  std::vector<float> data(n * 6);
  glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data());
  glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0);
  out.positions.resize(n);
  out.normals.resize(n);
  for (size_t v = 0; v < n; ++v) {
    out.positions[v] = glm::vec3(data[v * 6], data[v * 6 + 1], data[v * 6 + 2]);
    out.normals[v] = glm::vec3(data[v * 6 + 3], data[v * 6 + 4], data[v * 6 + 5]);
  }
  if (std::string e = gl::errorString(); !e.empty()) return Error{"capture: " + e};
  return Ok{};
}

}  // namespace skin::render
