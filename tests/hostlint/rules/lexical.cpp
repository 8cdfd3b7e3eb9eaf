// Names in comments and disabled code are not lookups; raw strings, #defines, adjacent literals
// and line splices are read as the compiler reads them. Against shaders/reference.
#include <glad/glad.h>

#define LIGHT "dirLight"
#define ON LIGHT ".on"
#define OLD_LIGHT "dirLite"

// glGetUniformLocation(program, "commentedOut.name");
/* glGetUniformLocation(program, "blockComment.name");
   glGetUniformLocation(program, "stillInTheComment"); */

void Light::bind(GLuint program)
{
#if 0
    glUniform1i(glGetUniformLocation(program, "disabled.name"), 1);
#else
    glUniform1i(glGetUniformLocation(program, ON), on);
#endif
    glUniform3fv(glGetUniformLocation(program, LIGHT ".dir"), 1, &dir[0]);
    glUniform3fv(glGetUniformLocation(program, R"(dirLight.ambient)"), 1, &ambient[0]);
    glUniform3fv(glGetUniformLocation(program, R"gl(dirLight.diffuse)gl"), 1, &diffuse[0]);
    glUniform3fv(glGetUniformLocation(program, "dirLight" ".specular"), 1, &specular[0]);
    glUniform3fv(glGetUniformLocation(program, "spot\
Light.pos"), 1, &pos[0]);
    const char* text = "glGetUniformLocation(program, \"inAString\")";
    glUniform1i(glGetUniformLocation(program, OLD_LIGHT ".on"), on);
    glUniform3fv(glGetUniformLocation(program, R"(dirLight.colour)"), 1, &c[0]);
}
