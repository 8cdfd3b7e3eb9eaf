// A Rust host: raw gl calls with C strings for the lit objects and the skybox, glium's uniform!
// for a debug view.
use std::ffi::CString;

pub struct Scene {
    lit: u32,
    sky: u32,
}

impl Scene {
    pub fn new() -> Scene {
        Scene {
            lit: link_program("shaders/shader.vert", "shaders/shader.frag"),
            sky: link_program("shaders/skybox.vert", "shaders/skybox.frag"),
        }
    }

    pub fn draw(&self, eye: [f32; 3]) {
        unsafe {
            gl::UseProgram(self.lit);
            gl::Uniform3fv(gl::GetUniformLocation(self.lit, c"eye".as_ptr()), 1, eye.as_ptr());
            let on = CString::new("dirLight.on").unwrap();
            gl::Uniform1i(gl::GetUniformLocation(self.lit, on.as_ptr()), 1);
            let dir = CString::new("dirLight.direction").unwrap();
            gl::Uniform3f(gl::GetUniformLocation(self.lit, dir.as_ptr() as *const GLchar), 0.0, -1.0, 0.0);
            let shininess = CString::new("material.shininess").expect("a C string");
            gl::Uniform3f(gl::GetUniformLocation(self.lit, shininess.as_ptr()), 1.0, 1.0, 1.0);
            for member in ["ambient", "diffuse", "specular"] {
                let name = CString::new(format!("material.{}", member)).unwrap();
                gl::Uniform3f(gl::GetUniformLocation(self.lit, name.as_ptr()), 0.5, 0.5, 0.5);
            }
            gl::UseProgram(self.sky);
            gl::Uniform1i(gl::GetUniformLocation(self.sky, c"skybox".as_ptr()), 0);
        }
    }
}

// A glium view of the same shaders: glium looks the names up itself.
pub fn debug_view(target: &mut Frame, program: &Program, model: [[f32; 4]; 4]) {
    target
        .draw(&VERTICES, &INDICES, program, &uniform! { model: model, pointLight: 1.0, eyePosition: [0.0, 0.0, 1.0f32] }, &Default::default())
        .unwrap();
}
