# A moderngl host: uniforms set by name on the program object.
import moderngl


def draw(ctx, vertex_source, fragment_source, eye, model_bytes):
    prog = ctx.program(vertex_shader=vertex_source, fragment_shader=fragment_source)
    prog["eye"].value = eye
    prog["pointLight.atten"].value = 0.1
    prog["model"].write(model_bytes)
    settings = {"spotLight.cutof": 1}
    settings["spotLight.cutof"] = 2
