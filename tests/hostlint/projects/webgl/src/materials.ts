// A three.js material for the same shaders: its uniforms are looked up by their keys.
import * as THREE from "three";

export function litMaterial(eye: THREE.Vector3, vertexShader: string, fragmentShader: string): THREE.ShaderMaterial {
  const material = new THREE.ShaderMaterial({
    uniforms: {
      eye: { value: eye },
      "material.shininess": { value: 32.0 },
      "dirLight.direction": { value: new THREE.Vector3(0, -1, 0) },
      dirLight: { value: { on: true, dir: new THREE.Vector3(0, -1, 0) } },
    },
    vertexShader,
    fragmentShader,
  });
  material.uniforms.eye.value = eye;
  material.uniforms.Eye.value = eye;
  return material;
}
