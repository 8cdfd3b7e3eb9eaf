#version 330 core
// fiatlux-correct: eye - p and light - p computed per vertex, interpolated unnormalised (they are linear across a triangle) and normalised per fragment
// Student G: differences of positions are linear across a triangle, so interpolating them
// unnormalised gives exactly eye - p and light - p at the pixel.
in vec3 toEye;
in vec3 toPoint;
in vec3 toSpot;
in vec3 nWorld;

out vec4 color;

struct Material { vec3 ambient; vec3 diffuse; vec3 specular; float shininess; };
struct DirLight { bool on; vec3 dir; vec3 ambient; vec3 diffuse; vec3 specular; };
struct PointLight { bool on; vec3 pos; vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
struct SpotLight { bool on; vec3 pos; vec3 dir; float cutoff; float exponent;
                   vec3 ambient; vec3 diffuse; vec3 specular; float attenuation; };
uniform Material material;
uniform DirLight dirLight;
uniform PointLight pointLight;
uniform SpotLight spotLight;

float diffuseFactor(vec3 N, vec3 L) { return max(dot(N, L), 0.0); }
float specularFactor(vec3 N, vec3 L, vec3 V)
{
    return pow(max(dot(reflect(-L, N), V), 0.0), material.shininess);
}

void main()
{
    vec3 N = normalize(nWorld);
    vec3 V = normalize(toEye);
    vec3 result = vec3(0.0);

    if (dirLight.on) {
        vec3 L = normalize(-dirLight.dir);
        result += material.ambient * dirLight.ambient;
        result += material.diffuse * dirLight.diffuse * diffuseFactor(N, L);
        result += material.specular * dirLight.specular * specularFactor(N, L, V);
    }
    if (pointLight.on) {
        float d = length(toPoint);
        vec3 L = toPoint / d;
        float att = 1.0 / (pointLight.attenuation * d * d);
        result += material.ambient * pointLight.ambient;
        result += att * material.diffuse * pointLight.diffuse * diffuseFactor(N, L);
        result += att * material.specular * pointLight.specular * specularFactor(N, L, V);
    }
    if (spotLight.on) {
        float d = length(toSpot);
        vec3 L = toSpot / d;
        float cs = dot(normalize(spotLight.dir), -L);
        result += material.ambient * spotLight.ambient;
        if (acos(clamp(cs, -1.0, 1.0)) <= spotLight.cutoff) {
            float att = pow(max(cs, 0.0), spotLight.exponent) / (spotLight.attenuation * d * d);
            result += att * material.diffuse * spotLight.diffuse * diffuseFactor(N, L);
            result += att * material.specular * spotLight.specular * specularFactor(N, L, V);
        }
    }
    color = vec4(result, 1.0);
}
