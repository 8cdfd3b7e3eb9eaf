# A PyOpenGL host: one class holding the lit program and the axes' program.
from OpenGL.GL import *


class Renderer:
    def __init__(self):
        self.lit = load_program("shaders/shader.vert", "shaders/shader.frag")
        self.axes = load_program("shaders/axes.vert", "shaders/axes.frag")

    def set_lights(self, light):
        glUseProgram(self.lit)
        glUniform3fv(glGetUniformLocation(self.lit, "pointLight.pos"), 1, light.pos)
        glUniform1f(glGetUniformLocation(self.lit, "spotLight.cutof"), 0.9)
        glUniform1i(glGetUniformLocation(self.lit, "dirLight.on"), 1)
        for member in ("ambient", "diffuse", "specular"):
            glUniform3f(glGetUniformLocation(self.lit, f"dirLight.{member}"), 1.0, 1.0, 1.0)
        glUniform3f(glGetUniformLocation(self.lit, "material.shininess"), 1.0, 1.0, 1.0)

    def draw_axes(self):
        glUseProgram(self.axes)
        glUniform3f(glGetUniformLocation(self.axes, "axisColor"), 1.0, 0.0, 0.0)
        if glGetUniformLocation(self.axes, "axisWidth") < 0:
            print('''no "axisWidth" here''')
