// The slides' DirectionalLight.cpp (CSE 167 "Fiat Lux" discussion), as shown.
#include "DirectionalLight.h"

void DirectionalLight::bind(GLuint shaderProgram)
{
    GLuint lightAttrID = glGetUniformLocation(shaderProgram,
    "dirLight.on");
    glUniform1i(lightAttrID, on);
    lightAttrID = glGetUniformLocation(shaderProgram,
    "dirLight.dir");
    glUniform3fv(lightAttrID, 1, &direction[0]);
}
