#include "Renderer.h"

GLuint LoadShaders(const char* vertexPath, const char* fragmentPath);
std::string readFile(const char* path);
void tint(GLuint program, const glm::vec3& c);

void Renderer::init()
{
    m_lit = new ShaderProgram("shaders/shader.vert", "shaders/shader.frag");
    m_particles = std::make_unique<ShaderProgram>("shaders/particle.vert", "shaders/particle.frag");
    axesProgram = LoadShaders("shaders/axes.vs", "shaders/axes.fs");
    initSkybox();

    m_lit->use();
    static const char* kMaterial[] = {"material.ambient", "material.diffuse", "material.specular"};
    for (const char* member : kMaterial)
        m_lit->SetUniform(member, glm::vec3(0.5f));
    m_lit->SetUniform("material.shininess", 32.0f);
    setLights(*m_lit);
}

void Renderer::initSkybox()
{
    const std::string vs = readFile("shaders/skybox.vert");
    const std::string fs = readFile("shaders/skybox.frag");
    const char* v = vs.c_str();
    const char* f = fs.c_str();
    GLuint vsh = glCreateShader(GL_VERTEX_SHADER), fsh = glCreateShader(GL_FRAGMENT_SHADER);
    glShaderSource(vsh, 1, &v, nullptr);
    glShaderSource(fsh, 1, &f, nullptr);
    m_skybox = glCreateProgram();
    glAttachShader(m_skybox, vsh);
    glAttachShader(m_skybox, fsh);
    glLinkProgram(m_skybox);
}

void Renderer::setLights(const ShaderProgram& s)
{
    s.setFlag("dirLight.on", true);
    s.SetUniform("dirLight.dir", sun.dir);
    s.SetUniform("dirLight.ambient", sun.ambient);
    s.SetUniform("dirLight.diffuse", sun.diffuse);
    s.SetUniform("dirLight.specular", sun.specular);

    s.setFlag("pointLight.on", true);
    s.SetUniform("pointLight.pos", bulb.pos);
    s.SetUniform("pointLight.ambient", bulb.ambient);
    s.SetUniform("pointLight.diffuse", bulb.diffuse);
    s.SetUniform("pointLight.specular", bulb.specular);
    s.SetUniform("pointLight.atten", bulb.atten);

    s.setFlag("spotLight.on", true);
    s.SetUniform("spotLight.pos", torch.pos);
    s.SetUniform("spotLight.dir", torch.dir);
    s.SetUniform("spotLight.cutOff", torch.cutoff);
    s.SetUniform("spotLight.ambient", torch.ambient);
    s.SetUniform("spotLight.diffuse", torch.diffuse);
    s.SetUniform("spotLight.specular", torch.specular);
    s.SetUniform("spotLight.attenuation", 2.0f);
}

void Renderer::draw(const Camera& camera)
{
    const glm::mat4 model(1.0f);
    m_lit->use();
    m_lit->SetUniform("model", model);
    m_lit->SetUniform("view", camera.view);
    m_lit->SetUniform("projection", camera.projection);
    glUniformMatrix4fv(glGetUniformLocation(m_lit->id, "eye"), 1, GL_FALSE, &camera.view[0][0]);
    m_lit->SetUniform("pointLight.pos", 2.0f);
    m_lit->setUniform4Vec("lightColor", particleColor);
    tint(m_lit->id, glm::vec3(1.0f));
    glDrawArrays(GL_TRIANGLES, 0, 36);

    drawParticles(camera);
    glUseProgram(m_skybox);
    glUniformMatrix4fv(glGetUniformLocation(m_skybox, "skyView"), 1, GL_FALSE, &camera.view[0][0]);
    drawAxes();
}

void Renderer::drawParticles(const Camera& camera)
{
    m_particles->use();
    m_particles->setUniform4Vec("color", particleColor);
    m_particles->SetUniform("projection", camera.projection);
    m_particles->SetUniform("pointSize", 4.0f);
    m_particles->SetUniform("spotLight.exponent", 1.0f);  // the particles' program: not the lit one's
}

void Renderer::drawAxes()
{
    glUseProgram(axesProgram);
    glUniform3f(glGetUniformLocation(axesProgram, "axisColor"), 1.0f, 0.0f, 0.0f);
}

void tint(GLuint program, const glm::vec3& c)
{
    glUniform3fv(glGetUniformLocation(program, "eyeTint"), 1, &c[0]);
    glUniform4f(glGetUniformLocation(program, "material.tint"), c.x, c.y, c.z, 1.0f);
}
