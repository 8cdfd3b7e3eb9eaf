#version 410 core
// fiatlux-correct: lit in view space, the eye at the origin: no eye uniform, an interface block
in VS_OUT {
    vec3 posEye;
    vec3 normalEye;
} fs_in;

uniform mat4 view;

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight {
    bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
    vec3 ambient; vec3 diffuse; vec3 specular; float attenuation;
};

uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;

layout(location = 0) out vec4 outColor;

vec3 phong(vec3 N, vec3 L, vec3 V, vec3 Ld, vec3 Ls)
{
    float NdotL = max(dot(N, L), 0.0);
    vec3 R = reflect(-L, N);
    float RdotV = max(dot(R, V), 0.0);
    return material.diffuse * Ld * NdotL + material.specular * Ls * pow(RdotV, material.shininess);
}

void main()
{
    vec3 N = normalize(fs_in.normalEye);
    vec3 V = normalize(-fs_in.posEye);   // the eye sits at the origin of view space
    mat3 toEye = mat3(view);
    vec3 c = vec3(0.0);

    if (dirLight.on) {
        vec3 L = normalize(toEye * -dirLight.dir);
        c += material.ambient * dirLight.ambient + phong(N, L, V, dirLight.diffuse, dirLight.specular);
    }
    if (pointLight.on) {
        vec3 lightEye = (view * vec4(pointLight.pos, 1.0)).xyz;
        vec3 toLight = lightEye - fs_in.posEye;
        float dist2 = dot(toLight, toLight);
        vec3 L = normalize(toLight);
        c += material.ambient * pointLight.ambient;
        c += phong(N, L, V, pointLight.diffuse, pointLight.specular) / (pointLight.attenuation * dist2);
    }
    if (spotLight.on) {
        vec3 lightEye = (view * vec4(spotLight.pos, 1.0)).xyz;
        vec3 toLight = lightEye - fs_in.posEye;
        float dist2 = dot(toLight, toLight);
        vec3 L = normalize(toLight);
        vec3 axis = normalize(toEye * spotLight.dir);
        float cosTheta = dot(axis, -L);
        c += material.ambient * spotLight.ambient;
        if (acos(clamp(cosTheta, -1.0, 1.0)) <= spotLight.cutoff) {
            float falloff = pow(max(cosTheta, 0.0), spotLight.exponent);
            c += falloff * phong(N, L, V, spotLight.diffuse, spotLight.specular) / (spotLight.attenuation * dist2);
        }
    }
    outColor = vec4(c, 1.0);
}
