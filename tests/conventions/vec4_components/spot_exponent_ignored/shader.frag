#version 330 core
// fiatlux-mutant: term=spot mistake=spot_exponent_missing
struct Material {
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    int shininess;
};
struct Sun {
    int enabled;
    vec4 direction;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
};
struct Lamp {
    int enabled;
    vec4 position;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec3 attenuation;
};
struct Spot {
    int enabled;
    vec4 position;
    vec4 direction;
    float cosCutoff;
    int exponent;
    vec4 ambient;
    vec4 diffuse;
    vec4 specular;
    vec3 attenuation;
};

uniform Material uMaterial;
uniform Sun uSun;
uniform Lamp uLamp;
uniform Spot uSpot;
uniform vec4 uCameraPos;

in vec4 vPosition;
in vec3 vNormal;
out vec4 fragColor;

vec4 phong(vec3 n, vec3 l, vec3 v, vec4 Ld, vec4 Ls) {
    vec3 r = reflect(-l, n);
    vec4 diffuse = uMaterial.diffuse * Ld * max(dot(n, l), 0.0);
    vec4 specular = uMaterial.specular * Ls * pow(max(dot(r, v), 0.0), float(uMaterial.shininess));
    return diffuse + specular;
}

float falloff(vec3 k, float d) {
    return 1.0 / (k.x + k.y * d + k.z * d * d);
}

void main() {
    vec3 p = vPosition.xyz;
    vec3 n = normalize(vNormal);
    vec3 v = normalize(uCameraPos.xyz - p);
    vec4 color = vec4(0.0);
    if (uSun.enabled != 0) {
        vec3 l = normalize(-uSun.direction.xyz);
        color += uMaterial.ambient * uSun.ambient + phong(n, l, v, uSun.diffuse, uSun.specular);
    }
    if (uLamp.enabled != 0) {
        vec3 toLight = uLamp.position.xyz - p;
        float d = length(toLight);
        color += uMaterial.ambient * uLamp.ambient
               + falloff(uLamp.attenuation, d) * phong(n, toLight / d, v, uLamp.diffuse, uLamp.specular);
    }
    if (uSpot.enabled != 0) {
        vec3 toLight = uSpot.position.xyz - p;
        float d = length(toLight);
        vec3 l = toLight / d;
        float c = dot(normalize(uSpot.direction.xyz), -l);
        color += uMaterial.ambient * uSpot.ambient;
        if (c >= uSpot.cosCutoff)
            color += falloff(uSpot.attenuation, d)
                   * phong(n, l, v, uSpot.diffuse, uSpot.specular);
    }
    fragColor = vec4(color.rgb, 1.0);
}
