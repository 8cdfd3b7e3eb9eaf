// host-lookup-per-frame against shaders/reference: lookups in a function named for drawing, and in
// the main loop around glDrawArrays; the ones done once in init are fine.
#include <GLFW/glfw3.h>

void Renderer::init(GLuint program)
{
    modelLoc = glGetUniformLocation(program, "model");
}

void Renderer::drawScene(GLuint program)
{
    glUniformMatrix4fv(glGetUniformLocation(program, "view"), 1, GL_FALSE, &view[0][0]);
    glUniformMatrix4fv(glGetUniformLocation(program, "projection"), 1, GL_FALSE, &proj[0][0]);
    glUniformMatrix4fv(modelLoc, 1, GL_FALSE, &model[0][0]);
}

int main()
{
    GLuint program = link();
    GLint eyeLoc = glGetUniformLocation(program, "eye");
    while (!glfwWindowShouldClose(window)) {
        glUniform3fv(glGetUniformLocation(program, "eye"), 1, &eye[0]);
        glUniform1i(glGetUniformLocation(program, "dirLight.on"), 1);
        glDrawArrays(GL_TRIANGLES, 0, 36);
        glfwSwapBuffers(window);
    }
    for (int i = 0; i < 3; ++i) {
        glUniform1i(glGetUniformLocation(program, "pointLight.on"), 1);
    }
}
