#version 120
// fiatlux-correct: GLSL 1.20 per-fragment Phong in eye space from gl_LightSource[0..1] and gl_FrontMaterial, the cone tested on spotCosCutoff
varying vec3 eyePos;
varying vec3 eyeNormal;

// OpenGL's fixed-function law, 1 / (k_c + k_l d + k_q d^2), for light i at distance d.
float attenuation(int i, float d)
{
    return 1.0 / (gl_LightSource[i].constantAttenuation +
                  gl_LightSource[i].linearAttenuation * d +
                  gl_LightSource[i].quadraticAttenuation * d * d);
}

// One light's ambient, diffuse and specular, before attenuation and the spot factor.
vec3 phong(int i, vec3 n, vec3 l, vec3 v)
{
    vec3 r = reflect(-l, n);
    vec3 ambient = gl_FrontMaterial.ambient.rgb * gl_LightSource[i].ambient.rgb;
    vec3 diffuse = gl_FrontMaterial.diffuse.rgb * gl_LightSource[i].diffuse.rgb * max(dot(n, l), 0.0);
    vec3 specular = gl_FrontMaterial.specular.rgb * gl_LightSource[i].specular.rgb *
                    pow(max(dot(r, v), 0.0), gl_FrontMaterial.shininess);
    return ambient + diffuse + specular;
}

void main()
{
    vec3 n = normalize(eyeNormal);
    vec3 v = normalize(-eyePos);  // the eye sits at the origin of eye space
    vec3 color = vec3(0.0);

    vec3 toPoint = gl_LightSource[0].position.xyz - eyePos;
    float d0 = length(toPoint);
    color += attenuation(0, d0) * phong(0, n, toPoint / d0, v);

    vec3 toSpot = gl_LightSource[1].position.xyz - eyePos;
    float d1 = length(toSpot);
    vec3 l = toSpot / d1;
    float cosine = dot(normalize(gl_LightSource[1].spotDirection), -l);
    if (cosine >= gl_LightSource[1].spotCosCutoff) {
        float spot = pow(max(cosine, 0.0), gl_LightSource[1].spotExponent);
        color += spot * attenuation(1, d1) * phong(1, n, l, v);
    }
    gl_FragColor = vec4(color, 1.0);
}
