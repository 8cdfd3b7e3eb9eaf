#version 330 core
// fiatlux-mutant: term=diffuse mistake=dir_not_normalized
// Student X: lights in eye space; assumes the host sends a unit dirLight.dir and skips normalize().
in vec3 esPos;
in vec3 esNormal;
out vec4 fragColor;

uniform mat4 view;
struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                   vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;

vec3 phongTerm(vec3 N, vec3 L, vec3 V, vec3 Id, vec3 Is)
{
    vec3 R = 2.0 * dot(N, L) * N - L;
    return material.diffuse * Id * max(dot(N, L), 0.0) + material.specular * Is * pow(max(dot(R, V), 0.0), material.shininess);
}

void main()
{
    vec3 N = normalize(esNormal);
    vec3 V = normalize(-esPos);
    vec3 total = vec3(0.0);

    if (dirLight.on) {
        vec3 L = mat3(view) * (-dirLight.dir);   // unit already, the host says (it does not)
        total += material.ambient * dirLight.ambient + phongTerm(N, L, V, dirLight.diffuse, dirLight.specular);
    }
    if (pointLight.on) {
        vec3 D = vec3(view * vec4(pointLight.pos, 1.0)) - esPos;
        float d = length(D);
        total += material.ambient * pointLight.ambient
               + phongTerm(N, D / d, V, pointLight.diffuse, pointLight.specular) / (pointLight.attenuation * d * d);
    }
    if (spotLight.on) {
        vec3 D = vec3(view * vec4(spotLight.pos, 1.0)) - esPos;
        float d = length(D);
        vec3 L = D / d;
        float c = dot(normalize(mat3(view) * spotLight.dir), -L);
        total += material.ambient * spotLight.ambient;
        if (c >= cos(spotLight.cutoff))
            total += pow(max(c, 0.0), spotLight.exponent) * phongTerm(N, L, V, spotLight.diffuse, spotLight.specular)
                   / (spotLight.attenuation * d * d);
    }
    fragColor = vec4(total, 1.0);
}
