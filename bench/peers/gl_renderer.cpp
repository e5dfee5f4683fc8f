// The peer: the same scenes on Mesa's legacy OpenGL fixed-function pipeline, rendered by
// llvmpipe through OSMesa (Debian libosmesa6-dev), the way a D3D9 program would run on
// GL today. D3D's matrices are converted (row vectors to GL's columns, z from [0, 1] to
// [-1, 1], and half a pixel so that GL's pixel centres sample where D3D's do), so both
// implementations draw the same picture.
#include "frames/renderer.h"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace bench {

namespace {

// p' = p A B in D3D's row-vector form.
void multiply(const float a[16], const float b[16], float out[16])
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) {
            float s = 0;
            for (int k = 0; k < 4; ++k) s += a[r * 4 + k] * b[k * 4 + c];
            out[r * 4 + c] = s;
        }
}

void color(uint32_t c, float out[4])
{
    out[0] = float((c >> 16) & 0xFF) / 255, out[1] = float((c >> 8) & 0xFF) / 255, out[2] = float(c & 0xFF) / 255;
    out[3] = float(c >> 24) / 255;
}

class GlRenderer final : public Renderer {
public:
    explicit GlRenderer(const Scene &s) : s_(s), buffer_(size_t(s.width) * s.height)
    {
        context_ = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, nullptr);
        if (!context_ || !OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, s.width, s.height))
            throw std::runtime_error("no OSMesa context");
        OSMesaPixelStore(OSMESA_Y_UP, 0); // row 0 is the top, as D3D's
        glViewport(0, 0, s.width, s.height);
        if (s.kind == Kind::Lit) setUpLit();
        else if (s.kind == Kind::Textured) setUpTextured();
        else if (s.kind == Kind::Sprites) setUpSprites();
        else setUpQuads(s.kind == Kind::Fill ? fillQuads(s) : drawCallQuads(s));
    }

    ~GlRenderer() override
    {
        glDeleteTextures(2, textures_);
        OSMesaDestroyContext(context_);
    }

    void frame(int f) override
    {
        OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, s_.width, s_.height);
        glClearColor(0, 0, 0, 1);
        glClearDepth(1.0);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (s_.kind == Kind::Lit || s_.kind == Kind::Textured) {
            float world[16], worldView[16];
            worldOf(s_, f, world);
            multiply(world, s_.view, worldView);
            glMatrixMode(GL_MODELVIEW);
            glLoadMatrixf(worldView); // D3D's row-major rows are GL's column-major columns
            if (s_.indices.empty()) glDrawArrays(GL_TRIANGLE_STRIP, 0, GLsizei(s_.vertices.size()));
            else glDrawElements(GL_TRIANGLES, GLsizei(s_.indices.size()), GL_UNSIGNED_INT, s_.indices.data());
        } else if (s_.kind == Kind::Sprites) {
            glDrawElements(GL_TRIANGLES, GLsizei(s_.indices.size()), GL_UNSIGNED_INT, s_.indices.data());
        } else if (s_.kind == Kind::Fill) {
            for (int k = 0; k < s_.quads; ++k) glDrawArrays(GL_TRIANGLE_STRIP, 4 * k, 4);
        } else {
            for (int i = 0; i < s_.quads; ++i) {
                if (i & 1) glEnable(GL_BLEND);
                else glDisable(GL_BLEND);
                glDrawArrays(GL_TRIANGLE_STRIP, 4 * i, 4);
            }
        }
        glFinish();
    }

    std::vector<uint32_t> pixels() override
    {
        std::vector<uint32_t> out(buffer_);
        for (uint32_t &p : out) p |= 0xFF000000u; // as an X8R8G8B8 target reads back
        return out;
    }

private:
    void setUpCamera()
    {
        // Projection: D3D's, then z from [0, 1] to [-1, 1] and the half-pixel shift.
        const float w = float(s_.width), h = float(s_.height);
        const float shift[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.0f / w, -1.0f / h, 0, 1};
        const float depth[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, 0, 0, 0, -1, 1};
        float a[16], projection[16];
        multiply(s_.projection, shift, a);
        multiply(a, depth, projection);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(projection);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        if (!s_.indices.empty()) {
            // OSMesa's top-row-first layout renders y down, as D3D does, so the winding D3D
            // keeps (clockwise on screen, CULL_CCW) is GL's clockwise too.
            glEnable(GL_CULL_FACE);
            glFrontFace(GL_CW);
            glCullFace(GL_BACK);
        }
    }

    // Texture unit `unit`: a texture's levels as D3D's A8R8G8B8 (BGRA bytes), sampled by
    // texture coordinates whose v = 0 is the first row, as D3D's; MODULATE what came before.
    void setUpTexture(int unit, const Texture &t, bool trilinear)
    {
        glActiveTexture(GLenum(GL_TEXTURE0 + unit));
        glGenTextures(1, &textures_[unit]);
        glBindTexture(GL_TEXTURE_2D, textures_[unit]);
        for (size_t l = 0; l < t.levels.size(); ++l) {
            const GLsizei w = std::max(1, t.size >> l);
            glTexImage2D(GL_TEXTURE_2D, GLint(l), GL_RGBA8, w, w, 0, GL_BGRA, GL_UNSIGNED_BYTE, t.levels[l].data());
        }
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(t.levels.size() - 1));
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, trilinear ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
    }

    void setUpTextured()
    {
        setUpCamera();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &s_.vertices[0].x);
        glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, sizeof(Vertex), &s_.vertices[0].color);
        const bool twoStages = !s_.lightMap.levels.empty();
        for (int unit = 0; unit < (twoStages ? 2 : 1); ++unit) {
            glClientActiveTexture(GLenum(GL_TEXTURE0 + unit));
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), unit ? &s_.vertices[0].u2 : &s_.vertices[0].u);
            setUpTexture(unit, unit ? s_.lightMap : s_.texture, unit ? false : s_.trilinear);
        }
        if (s_.fog != Fog::None) { // eye-space depth, as D3D's vertex fog and its w-based table fog
            glEnable(GL_FOG);
            float c[4];
            color(s_.fogColor, c);
            glFogfv(GL_FOG_COLOR, c);
            glFogi(GL_FOG_MODE, s_.fog == Fog::VertexLinear ? GL_LINEAR : GL_EXP2);
            glFogf(GL_FOG_START, s_.fogStart);
            glFogf(GL_FOG_END, s_.fogEnd);
            glFogf(GL_FOG_DENSITY, s_.fogDensity);
        }
    }

    void setUpSprites()
    {
        overlayProjection();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glVertexPointer(2, GL_FLOAT, sizeof(SpriteCorner), &s_.sprites[0].x);
        glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, sizeof(SpriteCorner), &s_.sprites[0].color);
        glTexCoordPointer(2, GL_FLOAT, sizeof(SpriteCorner), &s_.sprites[0].u);
        setUpTexture(0, s_.texture, false);
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 32.0f / 255);
    }

    void setUpLit()
    {
        setUpCamera();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glVertexPointer(3, GL_FLOAT, sizeof(Vertex), &s_.vertices[0].x);
        glNormalPointer(GL_FLOAT, sizeof(Vertex), &s_.vertices[0].nx);
        glEnable(GL_LIGHTING);
        float ambient[4];
        color(s_.ambient | 0xFF000000u, ambient);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE); // D3D's LOCALVIEWER default
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, s_.specular ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        const Material &m = s_.material;
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m.diffuse);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m.ambient);
        const float none[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, s_.specular ? m.specular : none);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, m.emissive);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, m.power < 128 ? m.power : 128);
        // Lights are given in world space: specify them under the view matrix.
        glMatrixMode(GL_MODELVIEW);
        glLoadMatrixf(s_.view);
        for (size_t i = 0; i < s_.lights.size() && i < 8; ++i) {
            const Light &l = s_.lights[i];
            const GLenum id = GLenum(GL_LIGHT0 + i);
            glEnable(id);
            glLightfv(id, GL_DIFFUSE, l.diffuse);
            glLightfv(id, GL_SPECULAR, l.specular);
            glLightfv(id, GL_AMBIENT, l.ambient);
            if (l.type == 3) {
                const float toLight[4] = {-l.direction[0], -l.direction[1], -l.direction[2], 0};
                glLightfv(id, GL_POSITION, toLight);
            } else {
                const float position[4] = {l.position[0], l.position[1], l.position[2], 1};
                glLightfv(id, GL_POSITION, position);
                glLightf(id, GL_CONSTANT_ATTENUATION, l.attenuation[0]);
                glLightf(id, GL_LINEAR_ATTENUATION, l.attenuation[1]);
                glLightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation[2]);
            }
        }
    }

    // Pre-transformed layers: D3D screen coordinates (pixel centres at integers, y down),
    // blended over what is there.
    void overlayProjection()
    {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-0.5, s_.width - 0.5, s_.height - 0.5, -0.5, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }

    void setUpQuads(const std::vector<Corner> &corners)
    {
        corners_ = corners;
        overlayProjection();
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(2, GL_FLOAT, sizeof(Corner), &corners_[0].x);
        // D3DCOLOR is B, G, R, A in memory on a little-endian machine.
        glColorPointer(GL_BGRA, GL_UNSIGNED_BYTE, sizeof(Corner), &corners_[0].color);
    }

    const Scene &s_;
    std::vector<uint32_t> buffer_;
    std::vector<Corner> corners_;
    OSMesaContext context_ = nullptr;
    GLuint textures_[2] = {};
};

} // namespace

std::unique_ptr<Renderer> makeGlRenderer(const Scene &scene) { return std::make_unique<GlRenderer>(scene); }

} // namespace bench
