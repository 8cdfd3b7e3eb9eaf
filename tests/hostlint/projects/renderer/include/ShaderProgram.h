// The project's shader class: its setters have names fiatlux's default list does not know, and
// some reach glGetUniformLocation only through another wrapper.
#pragma once

#include <string>

#include <glad/glad.h>
#include <glm/glm.hpp>

class ShaderProgram {
 public:
  ShaderProgram(const char* vertexPath, const char* fragmentPath);
  void use() const;
  GLint location(const std::string& name) const;
  void SetUniform(const std::string& name, float value) const;
  void SetUniform(const std::string& name, const glm::vec3& value) const;
  void SetUniform(const std::string& name, const glm::mat4& value) const;
  void setUniform4Vec(const std::string& name, const glm::vec4& value) const;
  void SetUniformInt(const std::string& name, int value) const;
  void setFlag(const std::string& name, bool on) const { SetUniformInt(name, on ? 1 : 0); }

  GLuint id = 0;
};
