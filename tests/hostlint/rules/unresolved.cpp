// host-name-unresolved against shaders/reference: names fiatlux cannot read are notes; a wrapper
// passing its parameter through is not (its callers are checked instead).
#include <string>

class Shader {
public:
    void setVec3(const std::string& name, const glm::vec3& v) const
    {
        glUniform3fv(glGetUniformLocation(id, name.c_str()), 1, &v[0]);
    }
    GLuint id;
};

void PointLight::bind(GLuint program, const std::string& prefix)
{
    glUniform3fv(glGetUniformLocation(program, (prefix + ".pos").c_str()), 1, &pos[0]);
    glUniform1i(glGetUniformLocation(program, uniformName.c_str()), on);
    glUniform1f(glGetUniformLocation(program, names[3]), attenuation);
}
