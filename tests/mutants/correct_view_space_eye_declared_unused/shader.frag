#version 330 core
// fiatlux-correct: lit in view space with the eye at the origin, the eye uniform declared but unused (a lint warning, not a failure), inline uniform struct declarations
// Student B: everything in view space; the camera sits at the origin there, so eye is not needed.
in vec3 esPos;
in vec3 esNormal;

uniform mat4 view;
uniform vec3 eye;   // declared because the handout says so; unused in view space

uniform struct Mat { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; } material;
uniform struct Sun { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; } dirLight;
uniform struct Bulb { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } pointLight;
uniform struct Torch { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                 vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; } spotLight;

out vec4 outColor;

vec3 toEyeDir(vec3 w)   { return mat3(view) * w; }
vec3 toEyePoint(vec3 w) { return (view * vec4(w, 1.0)).xyz; }

void main()
{
    vec3 N = normalize(esNormal);
    vec3 V = normalize(-esPos);
    vec3 Ka = material.ambient, Kd = material.diffuse, Ks = material.specular;
    float a = material.shininess;
    vec3 col = vec3(0.0);

    if (dirLight.on) {
        vec3 L = normalize(-toEyeDir(dirLight.dir));
        vec3 R = reflect(-L, N);
        col += Ka * dirLight.ambient
             + Kd * dirLight.diffuse * max(dot(N, L), 0.0)
             + Ks * dirLight.specular * pow(max(dot(R, V), 0.0), a);
    }
    if (pointLight.on) {
        vec3 D = toEyePoint(pointLight.pos) - esPos;
        float d = length(D);
        vec3 L = D / d;
        vec3 R = reflect(-L, N);
        vec3 ds = Kd * pointLight.diffuse * max(dot(N, L), 0.0)
                + Ks * pointLight.specular * pow(max(dot(R, V), 0.0), a);
        col += Ka * pointLight.ambient + ds / (pointLight.attenuation * d * d);
    }
    if (spotLight.on) {
        vec3 D = toEyePoint(spotLight.pos) - esPos;
        float d = length(D);
        vec3 L = D / d;
        vec3 S = normalize(toEyeDir(spotLight.dir));
        float c = dot(S, -L);
        col += Ka * spotLight.ambient;
        if (acos(clamp(c, -1.0, 1.0)) <= spotLight.cutoff) {
            vec3 R = reflect(-L, N);
            vec3 ds = Kd * spotLight.diffuse * max(dot(N, L), 0.0)
                    + Ks * spotLight.specular * pow(max(dot(R, V), 0.0), a);
            col += pow(max(c, 0.0), spotLight.exponent) * ds / (spotLight.attenuation * d * d);
        }
    }
    outColor = vec4(col, 1.0);
}
