// A WebGL host: two programs fetched from files, lookups through gl.getUniformLocation.
import { loadProgram } from "./gl-utils.js";

export async function init(gl) {
  const lit = await loadProgram(gl, "shaders/shader.vert", "shaders/shader.frag");
  const particles = await loadProgram(gl, "shaders/particle.vert", "shaders/particle.frag");
  const loc = {
    model: gl.getUniformLocation(lit, "model"),
    eye: gl.getUniformLocation(lit, "eye"),
    cutoff: gl.getUniformLocation(lit, "spotLight.cutOff"),
    color: gl.getUniformLocation(particles, "color"),
  };
  for (const member of ["ambient", "diffuse", "specular"]) {
    gl.uniform3f(gl.getUniformLocation(lit, `pointLight.${member}`), 1, 1, 1);
  }
  return { lit, particles, loc };
}

// The program is a parameter here: judged by its names alone.
export function drawLit(gl, program, light) {
  gl.useProgram(program);
  gl.uniform3fv(gl.getUniformLocation(program, "pointLight.pos"), light.pos);
  gl.uniform1f(gl.getUniformLocation(program, "pointLight.ambient"), 0.2);
  gl.uniform1f(gl.getUniformLocation(program, 'pointLight.atten'), light.attenuation);
}
