#version 300 es
// fiatlux-correct: GLSL ES 3.00 in an OpenGL ES context, precision highp
precision highp float;
in vec3 fragPos;
in vec3 fragNormal;

uniform vec3 eye;

uniform struct Material {
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float shininess;
} material;

uniform struct DirLight {
    bool on;
    vec3 dir;        // the direction the light travels
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
} dirLight;

uniform struct PointLight {
    bool on;
    vec3 pos;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
} pointLight;

uniform struct SpotLight {
    bool on;
    vec3 pos;
    vec3 dir;        // the cone's axis, away from the light
    float cutoff;    // half-angle, radians
    float exponent;
    vec3 ambient;
    vec3 diffuse;
    vec3 specular;
    float attenuation;
} spotLight;

out vec4 color;

// k_d L_d max(0, n.l) + k_s L_s max(0, r.v)^alpha, with r = reflect(-l, n)
vec3 diffuseSpecular(vec3 n, vec3 l, vec3 v, vec3 Ld, vec3 Ls)
{
    vec3 r = reflect(-l, n);
    vec3 diffuse = material.diffuse * Ld * max(0.0, dot(n, l));
    vec3 specular = material.specular * Ls * pow(max(0.0, dot(r, v)), material.shininess);
    return diffuse + specular;
}

void main()
{
    vec3 n = normalize(fragNormal);
    vec3 v = normalize(eye - fragPos);
    vec3 result = vec3(0.0);

    if (dirLight.on) {
        vec3 l = normalize(-dirLight.dir);
        result += material.ambient * dirLight.ambient;
        result += diffuseSpecular(n, l, v, dirLight.diffuse, dirLight.specular);
    }

    if (pointLight.on) {
        vec3 toLight = pointLight.pos - fragPos;
        float d = length(toLight);
        vec3 l = toLight / d;
        result += material.ambient * pointLight.ambient;
        result += diffuseSpecular(n, l, v, pointLight.diffuse, pointLight.specular)
                  / (pointLight.attenuation * d * d);
    }

    if (spotLight.on) {
        vec3 toLight = spotLight.pos - fragPos;
        float d = length(toLight);
        vec3 l = toLight / d;
        result += material.ambient * spotLight.ambient;
        float cosAngle = dot(normalize(spotLight.dir), -l);
        if (acos(clamp(cosAngle, -1.0, 1.0)) <= spotLight.cutoff) {
            float spot = pow(max(cosAngle, 0.0), spotLight.exponent);
            result += spot * diffuseSpecular(n, l, v, spotLight.diffuse, spotLight.specular)
                      / (spotLight.attenuation * d * d);
        }
    }

    color = vec4(result, 1.0);
}
