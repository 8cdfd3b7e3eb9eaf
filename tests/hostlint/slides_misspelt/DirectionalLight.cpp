// The slides' DirectionalLight::bind with two of the usual slips: a member spelt out in full and a
// struct name in the wrong case.
#include "DirectionalLight.h"

void DirectionalLight::bind(GLuint shaderProgram)
{
    GLuint lightAttrID = glGetUniformLocation(shaderProgram,
    "dirlight.on");
    glUniform1i(lightAttrID, on);
    lightAttrID = glGetUniformLocation(shaderProgram,
    "dirLight.direction");
    glUniform3fv(lightAttrID, 1, &direction[0]);
}
