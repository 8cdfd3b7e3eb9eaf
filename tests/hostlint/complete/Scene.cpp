// Every uniform of shaders/reference set once per light, the locations of the transforms kept.
#include "Shader.h"

namespace {
constexpr const char* kSpot = "spotLight";
}  // namespace

void Scene::init(Shader& shader)
{
    modelLoc_ = glGetUniformLocation(shader.ID, "model");
    viewLoc_ = glGetUniformLocation(shader.ID, "view");
    projectionLoc_ = glGetUniformLocation(shader.ID, "projection");
    eyeLoc_ = glGetUniformLocation(shader.ID, "eye");

    shader.setVec3("material.ambient", material.ambient);
    shader.setVec3("material.diffuse", material.diffuse);
    shader.setVec3("material.specular", material.specular);
    shader.setFloat("material.shininess", material.shininess);

    const std::string dir = "dirLight";
    shader.setBool(dir + ".on", true);
    shader.setVec3(dir + ".dir", sun.direction);
    shader.setVec3(dir + ".ambient", sun.ambient);
    shader.setVec3(dir + ".diffuse", sun.diffuse);
    shader.setVec3(dir + ".specular", sun.specular);

    shader.setBool("pointLight.on", true);
    shader.setVec3("pointLight.pos", bulb.position);
    shader.setVec3("pointLight.ambient", bulb.ambient);
    shader.setVec3("pointLight.diffuse", bulb.diffuse);
    shader.setVec3("pointLight.specular", bulb.specular);
    shader.setFloat("pointLight.attenuation", bulb.attenuation);

    const std::string spot = kSpot;
    for (const char* member : {"ambient", "diffuse", "specular"})
        shader.setVec3(spot + "." + member, glm::vec3(1.0f));  // fiatlux cannot read this one
    shader.setBool(spot + ".on", true);
    shader.setVec3(spot + ".pos", torch.position);
    shader.setVec3(spot + ".dir", torch.direction);
    shader.setFloat(spot + ".cutoff", torch.cutoff);
    shader.setFloat(spot + ".exponent", torch.exponent);
    shader.setVec3(spot + ".ambient", torch.ambient);
    shader.setVec3(spot + ".diffuse", torch.diffuse);
    shader.setVec3(spot + ".specular", torch.specular);
    shader.setFloat(spot + ".attenuation", torch.attenuation);
}

void Scene::render(const Camera& camera)
{
    glUniformMatrix4fv(modelLoc_, 1, GL_FALSE, &model[0][0]);
    glUniformMatrix4fv(viewLoc_, 1, GL_FALSE, &camera.view[0][0]);
    glUniformMatrix4fv(projectionLoc_, 1, GL_FALSE, &camera.projection[0][0]);
    glUniform3fv(eyeLoc_, 1, &camera.eye[0]);
    glDrawArrays(GL_TRIANGLES, 0, 36);
}
