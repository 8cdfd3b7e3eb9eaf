// host-uniform-type against shaders/arrays.*: the glUniform variant (or typed wrapper) must fit
// the uniform's GLSL type, and a count must fit the array.
#include <glad/glad.h>

void Material::bind(GLuint program, Shader& shader)
{
    glUniform1f(glGetUniformLocation(program, "material.ambient"), 0.2f);
    glUniformMatrix4fv(glGetUniformLocation(program, "material.diffuse"), 1, GL_FALSE, &m[0][0]);
    glUniform3fv(glGetUniformLocation(program, "material.specular"), 2, &s[0]);
    GLint shininess = glGetUniformLocation(program, "material.shininess");
    glUniform1i(shininess, 32);
    glUniform1fv(glGetUniformLocation(program, "weights"), 8, w);
    glUniform1fv(glGetUniformLocation(program, "weights[2]"), 2, w);
    glUniform1fv(glGetUniformLocation(program, "weights[2]"), 3, w);
    glUniform1i(glGetUniformLocation(program, "dirLight.on"), 1);
    glUniform1f(glGetUniformLocation(program, "pointLights[0].on"), 1.0f);
    glUniform1ui(glGetUniformLocation(program, "pointLights[1].on"), 1u);
    glUniform1i(glGetUniformLocation(program, "shadowMap"), 0);
    glUniform1f(glGetUniformLocation(program, "shadowMap"), 0.0f);
    shader.setFloat("numPointLights", 4);
    shader.setMat4("eye", eye);
    glProgramUniform3f(program, glGetUniformLocation(program, "spotLight.cutoff"), 1, 2, 3);
}

void Camera::init(GLuint program)
{
    viewLoc = glGetUniformLocation(program, "view");
    eyeLoc_ = glGetUniformLocation(program, "eye");
}

void Camera::upload()
{
    glUniformMatrix3fv(viewLoc, 1, GL_FALSE, &view[0][0]);
    glUniform3fv(this->eyeLoc_, 1, &eye[0]);
}
