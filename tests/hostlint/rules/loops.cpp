// Names built with an index, against shaders/arrays.*: every form becomes pointLights[*].member.
#include <cstdio>
#include <format>
#include <sstream>
#include <string>

void Lights::upload(GLuint program, Shader& shader)
{
    for (int i = 0; i < 4; ++i) {
        std::string base = "pointLights[" + std::to_string(i) + "]";
        glUniform1i(glGetUniformLocation(program, (base + ".on").c_str()), on[i]);
        shader.setVec3("pointLights[" + std::to_string(i) + "].pos", pos[i]);
        shader.setVec3(std::format("pointLights[{}].ambient", i), ambient[i]);
        char buf[64];
        std::snprintf(buf, sizeof buf, "pointLights[%d].diffuse", i);
        glUniform3fv(glGetUniformLocation(program, buf), 1, &diffuse[i][0]);
        std::ostringstream ss;
        ss << "pointLights[" << i << "].specular";
        glUniform3fv(glGetUniformLocation(program, ss.str().c_str()), 1, &specular[i][0]);
        shader.setFloat("pointLight[" + std::to_string(i) + "].attenuation", att[i]);
    }
    shader.setInt("numPointLights", 4);
    shader.setFloat("pointLights[4].attenuation", 1.0f);
    shader.setFloat("pointLights[3].attenuation", 1.0f);
    glUniform1fv(glGetUniformLocation(program, "weights"), 4, weights);
    glUniform1f(glGetUniformLocation(program, "weights[2]"), 0.5f);
    glUniform1f(glGetUniformLocation(program, "weights[4]"), 0.5f);
}
