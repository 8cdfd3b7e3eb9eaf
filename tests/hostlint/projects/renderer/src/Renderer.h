#pragma once

#include <memory>

#include "ShaderProgram.h"

struct Camera {
  glm::mat4 view, projection;
  glm::vec3 eye;
};

struct Light {
  glm::vec3 dir, pos, ambient, diffuse, specular;
  float atten, cutoff, exponent;
};

// Four programs: the lit objects (the pair fiatlux lints), particles, a skybox and the axes.
class Renderer {
 public:
  void init();
  void draw(const Camera& camera);

 private:
  void initSkybox();
  void setLights(const ShaderProgram& s);
  void drawParticles(const Camera& camera);
  void drawAxes();

  ShaderProgram* m_lit = nullptr;
  std::unique_ptr<ShaderProgram> m_particles;
  GLuint m_skybox = 0;
  GLuint axesProgram = 0;
  Light sun, bulb, torch;
  glm::vec4 particleColor{1.0f};
};
