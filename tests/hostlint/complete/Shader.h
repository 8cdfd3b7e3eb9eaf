// A LearnOpenGL-style shader class: the wrappers pass their parameter through to
// glGetUniformLocation, so their bodies are not lookups of their own; their callers are checked.
#pragma once

#include <string>

#include <glad/glad.h>
#include <glm/glm.hpp>

class Shader {
 public:
  unsigned int ID;

  void use() const { glUseProgram(ID); }
  void setBool(const std::string& name, bool value) const {
    glUniform1i(glGetUniformLocation(ID, name.c_str()), static_cast<int>(value));
  }
  void setInt(const std::string& name, int value) const {
    glUniform1i(glGetUniformLocation(ID, name.c_str()), value);
  }
  void setFloat(const std::string& name, float value) const {
    glUniform1f(glGetUniformLocation(ID, name.c_str()), value);
  }
  void setVec3(const std::string& name, const glm::vec3& value) const {
    glUniform3fv(glGetUniformLocation(ID, name.c_str()), 1, &value[0]);
  }
  void setMat4(const std::string& name, const glm::mat4& mat) const {
    glUniformMatrix4fv(glGetUniformLocation(ID, name.c_str()), 1, GL_FALSE, &mat[0][0]);
  }
};
