// host-name-inactive against shaders/arrays.*: fogColor is declared but the shader never uses it.
void Fog::bind(GLuint program)
{
    glUniform3fv(glGetUniformLocation(program, "fogColor"), 1, &color[0]);
}
