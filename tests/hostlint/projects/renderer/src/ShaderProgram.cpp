#include "ShaderProgram.h"

#include <fstream>
#include <sstream>

static std::string readFile(const char* path)
{
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

ShaderProgram::ShaderProgram(const char* vertexPath, const char* fragmentPath)
{
    const std::string vs = readFile(vertexPath), fs = readFile(fragmentPath);
    const char* sources[2] = {vs.c_str(), fs.c_str()};
    GLuint v = glCreateShader(GL_VERTEX_SHADER), f = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(v, 1, &sources[0], nullptr);
    glShaderSource(f, 1, &sources[1], nullptr);
    glCompileShader(v);
    glCompileShader(f);
    id = glCreateProgram();
    glAttachShader(id, v);
    glAttachShader(id, f);
    glLinkProgram(id);
}

void ShaderProgram::use() const { glUseProgram(id); }

GLint ShaderProgram::location(const std::string& name) const
{
    return glGetUniformLocation(id, name.c_str());
}

void ShaderProgram::SetUniform(const std::string& name, float value) const
{
    glUniform1f(location(name), value);
}

void ShaderProgram::SetUniform(const std::string& name, const glm::vec3& value) const
{
    glUniform3fv(location(name), 1, &value[0]);
}

void ShaderProgram::SetUniform(const std::string& name, const glm::mat4& value) const
{
    glUniformMatrix4fv(location(name), 1, GL_FALSE, &value[0][0]);
}

void ShaderProgram::setUniform4Vec(const std::string& name, const glm::vec4& value) const
{
    glUniform4fv(glGetUniformLocation(id, name.c_str()), 1, &value[0]);
}

void ShaderProgram::SetUniformInt(const std::string& name, int value) const
{
    glUniform1i(location(name), value);
}
