#version 110
// fiatlux-correct: GLSL 1.10, the point light and the spot light written out apart, the cone angle from spotCutoff in degrees, r by hand
varying vec3 P;
varying vec3 N;

void main()
{
    vec3 n = normalize(N);
    vec3 e = normalize(-P);
    vec3 ka = gl_FrontMaterial.ambient.rgb;
    vec3 kd = gl_FrontMaterial.diffuse.rgb;
    vec3 ks = gl_FrontMaterial.specular.rgb;

    // GL_LIGHT0: a point light.
    vec3 L0 = gl_LightSource[0].position.xyz - P;
    float dist0 = length(L0);
    L0 = L0 / dist0;
    vec3 R0 = 2.0 * dot(n, L0) * n - L0;
    float att0 = gl_LightSource[0].constantAttenuation + gl_LightSource[0].linearAttenuation * dist0 +
                 gl_LightSource[0].quadraticAttenuation * dist0 * dist0;
    vec3 point = ka * gl_LightSource[0].ambient.rgb +
                 kd * gl_LightSource[0].diffuse.rgb * max(0.0, dot(n, L0)) +
                 ks * gl_LightSource[0].specular.rgb * pow(max(0.0, dot(R0, e)), gl_FrontMaterial.shininess);

    // GL_LIGHT1: a spot light, its cutoff the cone's half-angle in degrees.
    vec3 L1 = gl_LightSource[1].position.xyz - P;
    float dist1 = length(L1);
    L1 = L1 / dist1;
    vec3 R1 = 2.0 * dot(n, L1) * n - L1;
    float att1 = gl_LightSource[1].constantAttenuation + gl_LightSource[1].linearAttenuation * dist1 +
                 gl_LightSource[1].quadraticAttenuation * dist1 * dist1;
    float cosAxis = dot(normalize(gl_LightSource[1].spotDirection), -L1);
    float angle = degrees(acos(clamp(cosAxis, -1.0, 1.0)));
    float spot = 0.0;
    if (angle <= gl_LightSource[1].spotCutoff)
        spot = pow(max(cosAxis, 0.0), gl_LightSource[1].spotExponent);
    vec3 spotColor = ka * gl_LightSource[1].ambient.rgb +
                     kd * gl_LightSource[1].diffuse.rgb * max(0.0, dot(n, L1)) +
                     ks * gl_LightSource[1].specular.rgb * pow(max(0.0, dot(R1, e)), gl_FrontMaterial.shininess);

    gl_FragColor = vec4(point / att0 + spot * spotColor / att1, 1.0);
}
