// The host side of the sample project: the uniform lookups fiatlux checks against the shaders
// (HOST src in CMakeLists.txt). Builds without GL: the GL calls are stand-ins that print.
#include <cstdio>

namespace {
const unsigned program = 1;
int glGetUniformLocation(unsigned /*program*/, const char* name) {
  std::printf("%s\n", name);
  return 0;
}
void glUniform1i(int /*location*/, int /*v*/) {}
void glUniform1f(int /*location*/, float /*v*/) {}
void glUniform3f(int /*location*/, float /*x*/, float /*y*/, float /*z*/) {}
void glUniformMatrix4fv(int /*location*/, int /*count*/, bool /*transpose*/, const float* /*m*/) {}
}  // namespace

int main() {
  const float identity[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  glUniformMatrix4fv(glGetUniformLocation(program, "model"), 1, false, identity);
  glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, false, identity);
  glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, false, identity);
  glUniform3f(glGetUniformLocation(program, "eye"), 0.0f, 0.0f, 5.0f);

  glUniform3f(glGetUniformLocation(program, "material.ambient"), 0.2f, 0.1f, 0.1f);
  glUniform3f(glGetUniformLocation(program, "material.diffuse"), 0.8f, 0.2f, 0.2f);
  glUniform3f(glGetUniformLocation(program, "material.specular"), 0.5f, 0.5f, 0.5f);
  glUniform1f(glGetUniformLocation(program, "material.shininess"), 32.0f);

  glUniform1i(glGetUniformLocation(program, "dirLight.on"), 1);
  glUniform3f(glGetUniformLocation(program, "dirLight.dir"), 0.0f, -1.0f, 0.0f);
  glUniform3f(glGetUniformLocation(program, "dirLight.ambient"), 0.1f, 0.1f, 0.1f);
  glUniform3f(glGetUniformLocation(program, "dirLight.diffuse"), 0.8f, 0.8f, 0.8f);
  glUniform3f(glGetUniformLocation(program, "dirLight.specular"), 1.0f, 1.0f, 1.0f);

  glUniform1i(glGetUniformLocation(program, "pointLight.on"), 1);
  glUniform3f(glGetUniformLocation(program, "pointLight.pos"), 1.0f, 2.0f, 3.0f);
  glUniform1f(glGetUniformLocation(program, "pointLight.attenuation"), 0.5f);
  glUniform3f(glGetUniformLocation(program, "pointLight.ambient"), 0.1f, 0.1f, 0.1f);
  glUniform3f(glGetUniformLocation(program, "pointLight.diffuse"), 0.8f, 0.8f, 0.8f);
  glUniform3f(glGetUniformLocation(program, "pointLight.specular"), 1.0f, 1.0f, 1.0f);

  glUniform1i(glGetUniformLocation(program, "spotLight.on"), 1);
  glUniform3f(glGetUniformLocation(program, "spotLight.pos"), 0.0f, 3.0f, 0.0f);
  glUniform3f(glGetUniformLocation(program, "spotLight.dir"), 0.0f, -1.0f, 0.0f);
  glUniform1f(glGetUniformLocation(program, "spotLight.cutoff"), 0.5f);
  glUniform1f(glGetUniformLocation(program, "spotLight.exponent"), 8.0f);
  glUniform1f(glGetUniformLocation(program, "spotLight.attenuation"), 0.5f);
  glUniform3f(glGetUniformLocation(program, "spotLight.ambient"), 0.1f, 0.1f, 0.1f);
  glUniform3f(glGetUniformLocation(program, "spotLight.diffuse"), 0.8f, 0.8f, 0.8f);
  glUniform3f(glGetUniformLocation(program, "spotLight.specular"), 1.0f, 1.0f, 1.0f);
  return 0;
}
