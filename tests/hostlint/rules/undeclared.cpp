// host-name-undeclared (shaders/reference): a whole struct, a wrong case, a misspelling, inputs;
// aPos and lampColor are like nothing declared (another program's?): warnings.
#include <glad/glad.h>

#include "Shader.h"

void Scene::setup(GLuint program, Shader& shader)
{
    GLint whole = glGetUniformLocation(program, "pointLight");
    glUniform3fv(whole, 1, &color[0]);
    shader.setFloat("spotLight.cutOff", cutoff);
    shader.setVec3("pointLight.position", position);
    GLint pos = glGetAttribLocation(program, "aPos");
    glBindAttribLocation(program, 1, "normals");
    GLint ok = glGetAttribLocation(program, "position");
    shader.setMat4("model", model);
    glUniform3fv(glGetUniformLocation(program, "lampColor"), 1, &lamp[0]);
}
