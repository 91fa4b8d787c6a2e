#include "bench/llvmpipe.hpp"

#include "bench/timing.hpp"

#if CANOPY_HAVE_OSMESA
#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h brings gl.h; glext.h adds the GL 2.x entry points libOSMesa exports.
#include <GL/glext.h>
#endif

namespace canopy::bench {

#if !CANOPY_HAVE_OSMESA

bool llvmpipe_built() {
    return false;
}

Result<PeerRun> llvmpipe_draw(const raster::Mesh&, const raster::Camera&, PeerShading, const PhongRig&, int,
                              std::vector<uint8_t>*, int) {
    return make_error(ErrorKind::Unsupported,
                      "built without OSMesa (install libosmesa6-dev and reconfigure)");
}

#else

bool llvmpipe_built() {
    return true;
}

namespace {

// GLSL 1.20 (GL 2.1): world-space Phong, as raster::shade_phong computes it.
const char* kPhongVs = R"(#version 120
attribute vec3 a_pos;
attribute vec3 a_nrm;
uniform mat4 u_view_proj;
varying vec3 v_pos;
varying vec3 v_nrm;
void main() {
    v_pos = a_pos;
    v_nrm = a_nrm;
    gl_Position = u_view_proj * vec4(a_pos, 1.0);
}
)";

const char* kPhongFs = R"(#version 120
uniform vec3 u_to_light;
uniform vec3 u_eye;
uniform vec4 u_terms; // ambient, diffuse, specular, shininess
varying vec3 v_pos;
varying vec3 v_nrm;
void main() {
    vec3 n = normalize(v_nrm);
    vec3 v = normalize(u_eye - v_pos);
    float nl = dot(n, u_to_light);
    float c = u_terms.x;
    if (nl > 0.0) {
        vec3 r = 2.0 * nl * n - u_to_light;
        c += u_terms.y * nl + u_terms.z * pow(max(dot(r, v), 0.0), u_terms.w);
    }
    gl_FragColor = vec4(vec3(c), 1.0);
}
)";

const char* kFlatVs = R"(#version 120
attribute vec3 a_pos;
uniform mat4 u_view_proj;
void main() { gl_Position = u_view_proj * vec4(a_pos, 1.0); }
)";

const char* kFlatFs = R"(#version 120
void main() { gl_FragColor = vec4(1.0, 0.5, 0.25, 1.0); }
)";

Error gl_error(const std::string& what) {
    return make_error(ErrorKind::Internal, "llvmpipe: " + what);
}

Result<GLuint> compile(GLenum kind, const char* src) {
    GLuint s = glCreateShader(kind);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetShaderInfoLog(s, sizeof log - 1, nullptr, log);
        return gl_error(std::string("shader does not compile: ") + log);
    }
    return s;
}

Result<GLuint> link_program(const char* vs_src, const char* fs_src) {
    auto vs = compile(GL_VERTEX_SHADER, vs_src);
    if (!vs) return vs.error();
    auto fs = compile(GL_FRAGMENT_SHADER, fs_src);
    if (!fs) return fs.error();
    GLuint p = glCreateProgram();
    glAttachShader(p, *vs);
    glAttachShader(p, *fs);
    glBindAttribLocation(p, 0, "a_pos");
    glBindAttribLocation(p, 1, "a_nrm");
    glLinkProgram(p);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[2048] = {0};
        glGetProgramInfoLog(p, sizeof log - 1, nullptr, log);
        return gl_error(std::string("program does not link: ") + log);
    }
    return p;
}

struct Context {
    OSMesaContext ctx = nullptr;
    ~Context() {
        if (ctx) OSMesaDestroyContext(ctx);
    }
};

} // namespace

Result<PeerRun> llvmpipe_draw(const raster::Mesh& mesh, const raster::Camera& camera, PeerShading shading,
                              const PhongRig& rig, int frames, std::vector<uint8_t>* rgba, int samples) {
    const int w = camera.width, h = camera.height;
    if (w <= 0 || h <= 0) return gl_error("empty frame");
    if (shading == PeerShading::Phong && mesh.normals.size() != mesh.positions.size())
        return gl_error("Phong needs one normal per vertex");

    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           24,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           2,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           1,
                           0};
    Context c;
    c.ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!c.ctx) return gl_error("OSMesaCreateContextAttribs failed (no GL 2.1 context)");
    std::vector<uint8_t> buffer(size_t(w) * size_t(h) * 4);
    if (!OSMesaMakeCurrent(c.ctx, buffer.data(), GL_UNSIGNED_BYTE, w, h))
        return gl_error("OSMesaMakeCurrent failed");

    PeerRun run;
    if (const GLubyte* r = glGetString(GL_RENDERER)) run.renderer = reinterpret_cast<const char*>(r);

    auto prog =
        shading == PeerShading::Phong ? link_program(kPhongVs, kPhongFs) : link_program(kFlatVs, kFlatFs);
    if (!prog) return prog.error();
    glUseProgram(*prog);
    glm::mat4 vp = camera.view_proj();
    glUniformMatrix4fv(glGetUniformLocation(*prog, "u_view_proj"), 1, GL_FALSE, &vp[0][0]);
    if (shading == PeerShading::Phong) {
        glm::vec3 l = glm::normalize(rig.to_light);
        glUniform3f(glGetUniformLocation(*prog, "u_to_light"), l.x, l.y, l.z);
        glUniform3f(glGetUniformLocation(*prog, "u_eye"), camera.eye.x, camera.eye.y, camera.eye.z);
        glUniform4f(glGetUniformLocation(*prog, "u_terms"), rig.ambient, rig.diffuse, rig.specular,
                    rig.shininess);
    }

    // Geometry uploaded once: interleaved position (+ normal) and 32-bit indices.
    const int stride = shading == PeerShading::Phong ? 6 : 3;
    std::vector<float> vertices;
    vertices.reserve(mesh.positions.size() * size_t(stride));
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec3& p = mesh.positions[i];
        vertices.insert(vertices.end(), {p.x, p.y, p.z});
        if (stride == 6) {
            const glm::vec3& n = mesh.normals[i];
            vertices.insert(vertices.end(), {n.x, n.y, n.z});
        }
    }
    GLuint buffers[2];
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, GLsizei(stride * sizeof(float)), nullptr);
    if (stride == 6) {
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, GLsizei(stride * sizeof(float)),
                              reinterpret_cast<const void*>(3 * sizeof(float)));
    }

    // MSAA: a multisampled colour + depth framebuffer, resolved by a blit.
    GLuint fbo = 0, rbo[2] = {0, 0};
    if (samples > 1) {
        auto gen_fb = reinterpret_cast<PFNGLGENFRAMEBUFFERSPROC>(OSMesaGetProcAddress("glGenFramebuffers"));
        auto bind_fb = reinterpret_cast<PFNGLBINDFRAMEBUFFERPROC>(OSMesaGetProcAddress("glBindFramebuffer"));
        auto gen_rb = reinterpret_cast<PFNGLGENRENDERBUFFERSPROC>(OSMesaGetProcAddress("glGenRenderbuffers"));
        auto bind_rb =
            reinterpret_cast<PFNGLBINDRENDERBUFFERPROC>(OSMesaGetProcAddress("glBindRenderbuffer"));
        auto storage = reinterpret_cast<PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC>(
            OSMesaGetProcAddress("glRenderbufferStorageMultisample"));
        auto attach = reinterpret_cast<PFNGLFRAMEBUFFERRENDERBUFFERPROC>(
            OSMesaGetProcAddress("glFramebufferRenderbuffer"));
        auto status = reinterpret_cast<PFNGLCHECKFRAMEBUFFERSTATUSPROC>(
            OSMesaGetProcAddress("glCheckFramebufferStatus"));
        if (!gen_fb || !bind_fb || !gen_rb || !bind_rb || !storage || !attach || !status)
            return gl_error("no framebuffer objects (GL 3.0 entry points missing)");
        GLint max_samples = 0;
        glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
        if (max_samples < samples)
            return gl_error(std::to_string(samples) + " samples asked, the context offers " +
                            std::to_string(max_samples));
        gen_fb(1, &fbo);
        bind_fb(GL_FRAMEBUFFER, fbo);
        gen_rb(2, rbo);
        bind_rb(GL_RENDERBUFFER, rbo[0]);
        storage(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
        attach(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rbo[0]);
        bind_rb(GL_RENDERBUFFER, rbo[1]);
        storage(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
        attach(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rbo[1]);
        if (status(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            return gl_error("multisampled framebuffer incomplete");
        glEnable(GL_MULTISAMPLE);
    }
    auto blit = reinterpret_cast<PFNGLBLITFRAMEBUFFERPROC>(OSMesaGetProcAddress("glBlitFramebuffer"));
    auto bind_fb = reinterpret_cast<PFNGLBINDFRAMEBUFFERPROC>(OSMesaGetProcAddress("glBindFramebuffer"));
    if (samples > 1 && (!blit || !bind_fb)) return gl_error("no glBlitFramebuffer");

    glViewport(0, 0, w, h);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_DITHER);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);

    const GLsizei count = GLsizei(mesh.indices.size());
    for (int f = -1; f < frames; ++f) { // frame -1: the untimed warm-up (shader JIT, buffer setup)
        double c0 = process_cpu_ms();
        auto t0 = Clock::now();
        if (samples > 1) bind_fb(GL_FRAMEBUFFER, fbo);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
        if (samples > 1) { // the resolve, into the OSMesa buffer
            bind_fb(GL_READ_FRAMEBUFFER, fbo);
            bind_fb(GL_DRAW_FRAMEBUFFER, 0);
            blit(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        glFinish();
        auto t1 = Clock::now();
        double c1 = process_cpu_ms();
        if (f < 0) continue;
        run.frame_ms.push_back(ms_between(t0, t1));
        run.cpu_ms.push_back(c1 - c0);
    }
    if (GLenum e = glGetError(); e != GL_NO_ERROR) return gl_error("GL error " + std::to_string(e));

    for (size_t i = 3; i < buffer.size(); i += 4) run.covered += buffer[i] != 0;
    if (rgba) { // OSMesa's first row is the bottom one
        rgba->resize(buffer.size());
        const size_t row = size_t(w) * 4;
        for (int y = 0; y < h; ++y)
            std::copy_n(buffer.data() + size_t(h - 1 - y) * row, row, rgba->data() + size_t(y) * row);
    }
    glDeleteBuffers(2, buffers);
    glDeleteProgram(*prog);
    return run;
}

#endif

} // namespace canopy::bench
