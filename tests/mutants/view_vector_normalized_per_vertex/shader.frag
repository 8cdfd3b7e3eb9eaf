#version 330 core
// fiatlux-mutant: term=interpolation mistake=unexplained
// Student W: optimises by normalising the view vector per vertex; the interpolated V is then used
// as is, no longer unit length nor the direction to the eye between vertices.
in vec3 P;
in vec3 N;
in vec3 V;
out vec4 FragColor;

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                   vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;

vec3 ds(vec3 n, vec3 l, vec3 Ld, vec3 Ls)
{
    return material.diffuse * Ld * max(dot(n, l), 0.0)
         + material.specular * Ls * pow(max(dot(reflect(-l, n), V), 0.0), material.shininess);
}

void main()
{
    vec3 n = normalize(N);
    vec3 c = vec3(0.0);
    if (dirLight.on)
        c += material.ambient * dirLight.ambient + ds(n, normalize(-dirLight.dir), dirLight.diffuse, dirLight.specular);
    if (pointLight.on) {
        vec3 L = pointLight.pos - P;
        float d = length(L);
        c += material.ambient * pointLight.ambient + ds(n, L / d, pointLight.diffuse, pointLight.specular)
             / (pointLight.attenuation * d * d);
    }
    if (spotLight.on) {
        vec3 L = spotLight.pos - P;
        float d = length(L);
        vec3 l = L / d;
        float k = dot(normalize(spotLight.dir), -l);
        c += material.ambient * spotLight.ambient;
        if (acos(clamp(k, -1.0, 1.0)) <= spotLight.cutoff)
            c += pow(max(k, 0.0), spotLight.exponent) * ds(n, l, spotLight.diffuse, spotLight.specular)
                 / (spotLight.attenuation * d * d);
    }
    FragColor = vec4(c, 1.0);
}
