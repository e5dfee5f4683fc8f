#include "backends/vulkan/ffp_shaders.h"
#include "util/hash.h"

#include <cfloat>
#include <string>

namespace d3d9emu::backend::vk {

size_t ShaderKeyHash::operator()(const ShaderKey &k) const { return size_t(fnv1a(&k, sizeof k)); }

ShaderKey shaderKeyFor(const DrawCall &call, bool uber, bool perPixelLighting, bool d3d9Raster)
{
    ShaderKey k;
    if (uber) {
        k.vertex.transformed = call.key.transformed;
        k.vertex.hasNormal = call.key.hasNormal;
        k.vertex.hasDiffuse = call.key.hasDiffuse;
        k.vertex.hasSpecular = call.key.hasSpecular;
        // The texture stages stay specialised: the uber-shader branches on the lighting.
        k.vertex.stageCount = call.key.stageCount;
        k.vertex.alphaTest = call.key.alphaTest;
        k.vertex.fog = call.key.fog;
        k.vertex.tableFog = call.key.tableFog;
        k.vertex.wFog = call.key.wFog;
        k.vertex.vertexFog = call.key.vertexFog;
        k.vertex.rangeFog = call.key.rangeFog;
        k.vertex.clipPlanes = call.key.clipPlanes; // which clip distances the shaders have
        std::memcpy(k.vertex.stages, call.key.stages, sizeof k.vertex.stages);
        if (call.key.stageCount) {
            k.vertex.normalize = call.key.normalize; // texgen reads these
            k.vertex.localViewer = call.key.localViewer;
        }
    } else {
        k.vertex = call.key;
    }
    k.flat = call.output.shade == D3DSHADE_FLAT;
    k.addSpecular = call.output.specularEnable && !uber; // the uber-shader reads it from kUberAddSpecular
    k.uber = uber;
    // As on the CPU backend: lit, Gouraud-shaded, filled triangles with normals.
    const bool triangles = call.primitive == D3DPT_TRIANGLELIST || call.primitive == D3DPT_TRIANGLESTRIP ||
                           call.primitive == D3DPT_TRIANGLEFAN;
    k.perPixel = perPixelLighting && call.key.stageCount == 0 && !call.key.fog && !call.output.alphaTest &&
                 !call.output.stencilEnable && call.key.lighting && !call.key.transformed && call.key.hasNormal && !k.flat &&
                 call.output.fill == D3DFILL_SOLID && triangles;
    if (k.perPixel && uber) { // the uber-shader branches on these; the fragment shader needs them
        k.vertex.lighting = 1;
    }
    if (call.output.alphaTest) k.alphaFunc = uint8_t(call.output.alphaFunc);
    if (call.primitive == D3DPT_POINTLIST) {
        k.pointSizeAttribute = call.layout.pointSize >= 0;
        k.pointScale = call.output.pointScale;
        k.pointSprite = call.output.pointSprite;
    }
    if (d3d9Raster) {
        if (call.primitive == D3DPT_LINELIST || call.primitive == D3DPT_LINESTRIP) k.raster = RasterRule::Lines;
        else if (triangles && call.output.fill == D3DFILL_WIREFRAME) k.raster = RasterRule::Wireframe;
        else if (triangles && call.output.fill == D3DFILL_POINT) k.raster = RasterRule::PointFill;
    }
    return k;
}

namespace {

void copy4(const Color4 &c, float out[4])
{
    out[0] = c.r;
    out[1] = c.g;
    out[2] = c.b;
    out[3] = c.a;
}

// D3D9's row-vector matrix, row i stored as GLSL's column i: GLSL's M * v is then v * M.
void copyMatrix(const float (*m)[4], int n, float out[16])
{
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out[r * 4 + c] = (r < n && c < n) ? m[r][c] : 0.0f;
}

} // namespace

void fillUniforms(const DrawCall &call, uint32_t targetWidth, uint32_t targetHeight, FfpUniforms &u)
{
    std::memset(&u, 0, sizeof u);
    const FfpConstants &c = *call.constants;
    const FfpKey &key = call.key;
    copyMatrix(c.worldView, 4, u.worldView);
    copyMatrix(c.worldViewProj, 4, u.worldViewProj);
    for (int r = 0; r < 3; ++r)
        for (int col = 0; col < 3; ++col) u.normalMatrix[r * 4 + col] = c.normalMatrix[r][col];
    copy4(c.materialDiffuse, u.materialDiffuse);
    copy4(c.materialAmbient, u.materialAmbient);
    copy4(c.materialSpecular, u.materialSpecular);
    copy4(c.materialEmissive, u.materialEmissive);
    copy4(c.globalAmbient, u.globalAmbient);
    std::memcpy(u.clipPlanes, c.clipPlanes, sizeof u.clipPlanes);
    const D3DVIEWPORT9 &vp = call.output.viewport;
    u.viewport[0] = float(vp.X);
    u.viewport[1] = float(vp.Y);
    u.viewport[2] = float(vp.Width);
    u.viewport[3] = float(vp.Height);
    u.target[0] = 2.0f / float(targetWidth);
    u.target[1] = 2.0f / float(targetHeight);
    u.target[2] = clampPointSize(call.output, call.output.pointSize); // point fill's corners: not scaled
    u.pointScale[0] = call.output.pointScaleA;
    u.pointScale[1] = call.output.pointScaleB;
    u.pointScale[2] = call.output.pointScaleC;
    u.pointRange[0] = call.output.pointSizeMin;
    u.pointRange[1] = call.output.pointSizeMax;
    u.pointRange[2] = call.output.pointSize; // scaled before the clamp: a size below the minimum counts
    u.target[3] = c.materialPower;
    // Filled triangles are snapped as the CPU backend snaps them; its lines and points are not.
    const bool triangles = call.primitive == D3DPT_TRIANGLELIST || call.primitive == D3DPT_TRIANGLESTRIP ||
                           call.primitive == D3DPT_TRIANGLEFAN;
    u.flags[3] = triangles && call.output.fill == D3DFILL_SOLID;
    u.depth[0] = vp.MinZ;
    u.depth[1] = vp.MaxZ;
    u.depth[2] = call.output.lastPixel ? 1.0f : 0.0f;
    u.depth[3] = float(call.output.cull);
    u.flags[0] = call.layout.positionFloats == 4;
    u.flags[1] = key.lighting ? key.lightCount : 0;
    u.flags[2] = (key.lighting ? kUberLighting : 0) | (key.specular ? kUberSpecular : 0) |
                 (key.localViewer ? kUberLocalViewer : 0) | (key.normalize ? kUberNormalize : 0) |
                 (call.output.specularEnable ? kUberAddSpecular : 0);
    u.sources[0] = int32_t(key.diffuseSource);
    u.sources[1] = int32_t(key.ambientSource);
    u.sources[2] = int32_t(key.specularSource);
    u.sources[3] = int32_t(key.emissiveSource);
    for (unsigned i = 0; i < key.lightCount && key.lighting; ++i) {
        const LightConstants &l = c.lights[i];
        FfpUniforms::Light &o = u.lights[i];
        copy4(l.diffuse, o.diffuse);
        copy4(l.specular, o.specular);
        copy4(l.ambient, o.ambient);
        o.position[0] = l.position[0];
        o.position[1] = l.position[1];
        o.position[2] = l.position[2];
        o.position[3] = l.range;
        o.direction[0] = l.direction[0];
        o.direction[1] = l.direction[1];
        o.direction[2] = l.direction[2];
        o.direction[3] = l.falloff;
        o.attenuation[0] = l.attenuation[0];
        o.attenuation[1] = l.attenuation[1];
        o.attenuation[2] = l.attenuation[2];
        o.attenuation[3] = l.cosHalfTheta;
        o.cone[0] = l.cosHalfPhi;
        o.cone[1] = float(int(key.lightKinds[i]));
    }
    for (unsigned s = 0; s < key.stageCount; ++s) {
        copyMatrix(c.textureMatrix[s], 4, u.textureMatrix[s]);
        copy4(c.stageConstant[s], u.stageConstant[s]);
        std::memcpy(u.bumpMatrix[s], c.bumpMatrix[s], sizeof u.bumpMatrix[s]);
        u.bumpLuminance[s][0] = c.bumpLuminance[s][0];
        u.bumpLuminance[s][1] = c.bumpLuminance[s][1];
    }
    copy4(c.textureFactor, u.textureFactor);
    u.alphaTest[0] = float(call.output.alphaRef);
    u.fog[0] = c.fogStart;
    u.fog[1] = c.fogEnd;
    u.fog[2] = c.fogDensity;
    copy4(c.fogColor, u.fogColor);
}

namespace {

// Per-pixel lighting: what the vertex shader hands on for the fragment shader to light;
// `direction` is "out" in the one and "in" in the other.
std::string surfaceVaryings(const std::string &direction)
{
    return "layout(location = 2) " + direction + " vec3 surfacePosition;\n" +
           "layout(location = 3) " + direction + " vec3 surfaceNormal;\n" +
           "layout(location = 4) " + direction + " vec4 surfaceVertexDiffuse;\n" +
           "layout(location = 5) " + direction + " vec4 surfaceVertexSpecular;\n";
}

// The user clip distances at both ends of a line (or the point), from the geometry shader
// to the fragment shader: planes 0-3, then 4-5.
std::string clipVaryings(const std::string &direction)
{
    std::string s;
    const char *names[4] = {"primClipLoA", "primClipHiA", "primClipLoB", "primClipHiB"};
    for (int i = 0; i < 4; ++i)
        s += "layout(location = " + std::to_string(22 + i) + ") flat " + direction + " vec4 " + names[i] + ";\n";
    return s;
}

// Lines and points by D3D9's rules: both ends (or the point), from the geometry shader
// to the fragment shader.
std::string rasterVaryings(const std::string &direction)
{
    std::string s;
    const char *names[6] = {"primDiffuseA", "primSpecularA", "primDiffuseB", "primSpecularB", "primScreenA", "primScreenB"};
    for (int i = 0; i < 6; ++i)
        s += "layout(location = " + std::to_string(i) + ") flat " + direction + " vec4 " + names[i] + ";\n";
    return s;
}

const char *kUniformBlock = R"(struct Light {
    vec4 diffuse, specular, ambient, position, direction, attenuation, cone;
};
layout(std140, set = 0, binding = 0) uniform Ffp {
    mat4 worldView, worldViewProj, normalMatrix;
    vec4 materialDiffuse, materialAmbient, materialSpecular, materialEmissive, globalAmbient;
    vec4 viewport, target, depth;
    ivec4 flags, sources;
    Light lights[8];
    mat4 textureMatrix[8];
    vec4 textureFactor;
    vec4 stageConstant[8];
    vec4 alphaTest;
    vec4 fog, fogColor;
    vec4 bumpMatrix[8], bumpLuminance[8];
    vec4 clipPlanes[6];
    vec4 pointScale, pointRange;
} u;
float sat(float v) { return v > 0.0 ? min(v, 1.0) : 0.0; }
vec4 sat(vec4 v) { return vec4(sat(v.x), sat(v.y), sat(v.z), sat(v.w)); }
// The CPU backend's 1/256-pixel grid, rounding half away from zero.
vec2 snap(vec2 s) { return sign(s) * floor(abs(s) * 256.0 + 0.5) / 256.0; }
// A D3D9 screen position (pixel centres at integers) in the clip space of a Vulkan
// viewport covering the whole target (pixel centres at halves).
vec4 screenToClip(vec2 s, float z, float w) { return vec4(((s + 0.5) * u.target.xy - 1.0) * w, z, w); }
// D3D9's viewport transform of x and y (w > 0, rhw = 1 / w), in the CPU backend's operations.
vec2 d3d9ViewportXY(vec4 c, float rhw) {
    precise float sx = u.viewport.x + (1.0 + c.x * rhw) * u.viewport.z * 0.5;
    precise float sy = u.viewport.y + (1.0 - c.y * rhw) * u.viewport.w * 0.5;
    return vec2(sx, sy);
}
// Clip space for Vulkan: filled triangles snapped as the CPU backend snaps them, so that
// both backends put a vertex on the same point of the grid; lines, points and vertices
// behind the eye keep the exact (unsnapped) mapping, written so that it holds for any w.
vec4 d3d9ClipToVulkan(vec4 c) {
    if (u.flags.w != 0 && c.w > 0.0) {
        precise float rhw = 1.0 / c.w;
        return screenToClip(snap(d3d9ViewportXY(c, rhw)), c.z, c.w);
    }
    vec4 v = u.viewport;
    vec2 scale = v.zw * u.target.xy * 0.5;
    vec2 offset = (2.0 * v.xy + 1.0 + v.zw) * u.target.xy * 0.5 - 1.0;
    return vec4(c.x * scale.x + c.w * offset.x, -c.y * scale.y + c.w * offset.y, c.z, c.w);
}
// The CPU backend's screen position (x, y, depth, 1/w) of a vertex inside the near and
// far planes; w = 0 marks one outside them, whose lines and points are not drawn.
vec4 d3d9Screen(vec4 c) {
    if (!(c.w > 0.0) || !(c.z >= 0.0) || !(c.z <= c.w)) return vec4(0.0);
    precise float rhw = 1.0 / c.w;
    precise float sz = u.depth.x + c.z * rhw * (u.depth.y - u.depth.x);
    return vec4(d3d9ViewportXY(c, rhw), sz, rhw);
}
)";

// Writes GLSL where each optional term is either decided now (specialised: the term is
// there or not) or at run time (uber: the term sits behind a test of the uniforms).
class Writer {
public:
    explicit Writer(bool uber) : uber_(uber) {}

    void line(const std::string &s) { text_ += std::string(indent_ * 4, ' ') + s + "\n"; }
    // Opens a term; returns whether its body must be written. Close it with end().
    bool begin(bool known, const std::string &runtimeTest)
    {
        if (!uber_) return known;
        line("if (" + runtimeTest + ") {");
        ++indent_;
        return true;
    }
    void end()
    {
        if (!uber_) return;
        --indent_;
        line("}");
    }
    void push() { ++indent_; }
    void pop() { --indent_; }
    bool uber() const { return uber_; }
    const std::string &text() const { return text_; }

private:
    bool uber_;
    int indent_ = 1;
    std::string text_;
};

const char *sourceColor(ColorSource s, const char *material)
{
    if (s == ColorSource::VertexDiffuse) return "diffuse";
    if (s == ColorSource::VertexSpecular) return "specular";
    return material;
}

// One light's contribution; `l` is its uniform, `kind` its type where known.
void writeLight(Writer &w, const FfpKey &key, const std::string &l, LightKind kind)
{
    const bool uber = w.uber();
    w.line("{");
    w.push();
    w.line("vec3 L;");
    w.line("float atten = 1.0;");
    if (uber) w.line("int kind = int(" + l + ".cone.y);");
    if (w.begin(kind == LightKind::Directional, "kind == 3")) w.line("L = -" + l + ".direction.xyz;");
    w.end();
    if (w.begin(kind != LightKind::Directional, "kind != 3")) {
        w.line("vec3 toLight = " + l + ".position.xyz - P;");
        w.line("float d2 = dot(toLight, toLight);");
        w.line("float dist = sqrt(d2);");
        w.line("L = toLight * (dist > 0.0 ? 1.0 / dist : 0.0);");
        w.line("vec3 a = " + l + ".attenuation.xyz;");
        // All-zero coefficients: FLT_MAX, not +inf, so that a black light stays black.
        w.line("atten = min(1.0 / (a.x + a.y * dist + a.z * d2), 3.40282347e38);");
        w.line("if (!(dist <= " + l + ".position.w)) atten = 0.0;");
        if (w.begin(kind == LightKind::Spot, "kind == 2")) {
            w.line("float rho = -dot(L, " + l + ".direction.xyz);");
            w.line("float cosTheta = " + l + ".attenuation.w, cosPhi = " + l + ".cone.x;");
            w.line("atten *= rho > cosTheta ? 1.0 : (rho <= cosPhi ? 0.0 : pow((rho - cosPhi) / (cosTheta - cosPhi), " +
                   l + ".direction.w));");
        }
        w.end();
    }
    w.end();
    w.line("ambientSum += atten * " + l + ".ambient.rgb;");
    if (key.hasNormal) { // no normal: N.L = 0, ambient only
        w.line("float ndotl = dot(N, L);");
        w.line("if (ndotl > 0.0) {");
        w.push();
        w.line("diffuseSum += ndotl * atten * " + l + ".diffuse.rgb;");
        if (w.begin(key.specular, "(u.flags.z & 2) != 0")) {
            if (w.begin(key.localViewer, "(u.flags.z & 4) != 0")) {
                w.line("float p2 = dot(P, P);");
                w.line("V = p2 > 0.0 ? -P * inversesqrt(p2) : vec3(0.0);");
            }
            w.end();
            w.line("vec3 H = L + V;");
            w.line("float h2 = dot(H, H);");
            // Light and viewer opposite: the half vector has no direction, so no highlight.
            w.line("if (h2 >= 1e-6) {");
            w.push();
            w.line("float ndoth = dot(N, H) * inversesqrt(h2);");
            w.line("if (ndoth > 0.0) specularSum += pow(ndoth, u.target.w) * atten * " + l + ".specular;");
            w.pop();
            w.line("}");
        }
        w.end();
        w.pop();
        w.line("}");
    }
    w.pop();
    w.line("}");
}

// Camera-space position P and normal N of the vertex.
void writeSurface(Writer &w, const FfpKey &key)
{
    w.line("vec4 cameraPosition = u.worldView * position;");
    w.line("vec3 P = cameraPosition.xyz;");
    w.line("if (u.flags.x != 0 && cameraPosition.w != 0.0) P /= cameraPosition.w;");
    if (!key.hasNormal) return;
    w.line("vec3 N = mat3(u.normalMatrix) * inNormal;");
    if (w.begin(key.normalize, "(u.flags.z & 8) != 0")) {
        w.line("float n2 = dot(N, N);");
        // A normal so long its square overflows: scale it down first.
        w.line("if (isinf(n2)) { N /= max(abs(N.x), max(abs(N.y), abs(N.z))); n2 = dot(N, N); }");
        w.line("N *= n2 > 0.0 ? inversesqrt(n2) : 0.0;");
    }
    w.end();
}

// The lights and the material at P and N, from the vertex colours `diffuse` and
// `specular`, into `litDiffuse` and `litSpecular`.
void writeLightSum(Writer &w, const FfpKey &key)
{
    const bool uber = w.uber();
    w.line("vec3 ambientSum = vec3(0.0), diffuseSum = vec3(0.0);");
    w.line("vec4 specularSum = vec4(0.0);");
    w.line("vec3 V = vec3(0.0, 0.0, -1.0); // orthogonal viewer");
    if (uber) {
        w.line("for (int i = 0; i < u.flags.y; ++i) {");
        w.push();
        writeLight(w, key, "u.lights[i]", LightKind::Point);
        w.pop();
        w.line("}");
        w.line("vec4 sourceColors[3] = vec4[3](vec4(0.0), diffuse, specular);");
        w.line("vec4 cd = u.sources.x == 0 ? u.materialDiffuse : sourceColors[u.sources.x];");
        w.line("vec4 ca = u.sources.y == 0 ? u.materialAmbient : sourceColors[u.sources.y];");
        w.line("vec4 cs = u.sources.z == 0 ? u.materialSpecular : sourceColors[u.sources.z];");
        w.line("vec4 ce = u.sources.w == 0 ? u.materialEmissive : sourceColors[u.sources.w];");
    } else {
        for (unsigned i = 0; i < key.lightCount; ++i)
            writeLight(w, key, "u.lights[" + std::to_string(i) + "]", key.lightKinds[i]);
        w.line(std::string("vec4 cd = ") + sourceColor(key.diffuseSource, "u.materialDiffuse") + ";");
        w.line(std::string("vec4 ca = ") + sourceColor(key.ambientSource, "u.materialAmbient") + ";");
        if (key.specular) w.line(std::string("vec4 cs = ") + sourceColor(key.specularSource, "u.materialSpecular") + ";");
        w.line(std::string("vec4 ce = ") + sourceColor(key.emissiveSource, "u.materialEmissive") + ";");
    }
    w.line("vec3 lit = ce.rgb + ca.rgb * (u.globalAmbient.rgb + ambientSum) + cd.rgb * diffuseSum;");
    w.line("vec4 litDiffuse = vec4(sat(lit.r), sat(lit.g), sat(lit.b), sat(cd.a));");
    if (uber) w.line("vec4 litSpecular = (u.flags.z & 2) != 0 ? sat(cs * specularSum) : vec4(0.0);");
    else w.line(key.specular ? "vec4 litSpecular = sat(cs * specularSum);" : "vec4 litSpecular = vec4(0.0);");
}


// --- Texture coordinates and the texture stages ------------------------------------------

const char *kComponents = "xyzw";

// The vertex shader's texture coordinates of sampled stage `s` (into outTex<s>): read from
// the vertex and padded as D3D9 pads them, or generated in camera space, then transformed.
void writeTexCoords(Writer &w, const FfpKey &key, unsigned s)
{
    const StageKey &st = key.stages[s];
    const std::string out = "outTex" + std::to_string(s);
    w.line("{");
    w.push();
    if (st.texGen == 0) {
        const std::string in = "inTex" + std::to_string(st.coordSet);
        switch (st.coordSize) {
        case 0: w.line("vec4 t = vec4(0.0);"); break;
        case 1: w.line("vec4 t = vec4(" + in + ".x, 1.0, 0.0, 0.0);"); break;
        case 2: w.line("vec4 t = vec4(" + in + ".xy, 1.0, 0.0);"); break;
        case 3: w.line("vec4 t = vec4(" + in + ".xyz, 1.0);"); break;
        default: w.line("vec4 t = " + in + ";"); break;
        }
    } else {
        w.line("vec3 tp = (u.worldView * vec4(inPosition.xyz, 1.0)).xyz;");
        w.line(key.hasNormal ? "vec3 tn = mat3(u.normalMatrix) * inNormal;" : "vec3 tn = vec3(0.0);");
        if (key.normalize) w.line("{ float n2 = dot(tn, tn); tn *= n2 > 0.0 ? inversesqrt(n2) : 0.0; }");
        if (st.texGen == 1) {
            w.line("vec4 t = vec4(tn, 1.0);");
        } else if (st.texGen == 2) {
            w.line("vec4 t = vec4(tp, 1.0);");
        } else {
            if (key.localViewer) w.line("float e2 = dot(tp, tp); vec3 e = tp * (e2 > 0.0 ? inversesqrt(e2) : 0.0);");
            else w.line("vec3 e = vec3(0.0, 0.0, 1.0);");
            w.line("vec3 r = e - 2.0 * dot(e, tn) * tn;");
            if (st.texGen == 3) {
                w.line("vec4 t = vec4(r, 1.0);");
            } else { // sphere map, as OpenGL's of the same vector (z towards the eye)
                w.line("float m = 2.0 * sqrt(r.x * r.x + r.y * r.y + (1.0 - r.z) * (1.0 - r.z));");
                w.line("float mi = m > 0.0 ? 1.0 / m : 0.0;");
                w.line("vec4 t = vec4(r.x * mi + 0.5, r.y * mi + 0.5, 0.0, 1.0);");
            }
        }
    }
    w.line(out + (st.transformCount ? " = u.textureMatrix[" + std::to_string(s) + "] * t;" : " = t;"));
    // COUNTn: the output's components from n on are 0, as the CPU backend.
    static const char *kDropped[4] = {"", ".yzw = vec3(0.0);", ".zw = vec2(0.0);", ".w = 0.0;"};
    if (st.transformCount && st.transformCount < 4) w.line(out + kDropped[st.transformCount]);
    w.pop();
    w.line("}");
}

// An argument of a stage as a vec4, its modifiers applied.
std::string argument(uint8_t arg, unsigned s)
{
    std::string v;
    switch (arg & D3DTA_SELECTMASK) {
    case D3DTA_DIFFUSE: v = "diffuse"; break;
    case D3DTA_CURRENT: v = "current"; break;
    case D3DTA_TEXTURE: v = "texel"; break;
    case D3DTA_TFACTOR: v = "u.textureFactor"; break;
    case D3DTA_SPECULAR: v = "specular"; break;
    case D3DTA_TEMP: v = "temp"; break;
    default: v = "u.stageConstant[" + std::to_string(s) + "]"; break;
    }
    if (arg & D3DTA_ALPHAREPLICATE) v = "vec4(" + v + ".a)";
    if (arg & D3DTA_COMPLEMENT) v = "(1.0 - " + v + ")";
    return v;
}

// An operation on vec4 arguments, before saturation.
std::string operation(uint8_t op, const std::string &a1, const std::string &a2, const std::string &a0)
{
    switch (op) {
    case D3DTOP_SELECTARG1: return a1;
    case D3DTOP_SELECTARG2: return a2;
    case D3DTOP_MODULATE: return a1 + " * " + a2;
    case D3DTOP_MODULATE2X: return a1 + " * " + a2 + " * 2.0";
    case D3DTOP_MODULATE4X: return a1 + " * " + a2 + " * 4.0";
    case D3DTOP_ADD: return a1 + " + " + a2;
    case D3DTOP_ADDSIGNED: return a1 + " + " + a2 + " - 0.5";
    case D3DTOP_ADDSIGNED2X: return "(" + a1 + " + " + a2 + " - 0.5) * 2.0";
    case D3DTOP_SUBTRACT: return a1 + " - " + a2;
    case D3DTOP_ADDSMOOTH: return a1 + " + " + a2 + " - " + a1 + " * " + a2;
    case D3DTOP_BLENDDIFFUSEALPHA: return a1 + " * diffuse.a + " + a2 + " * (1.0 - diffuse.a)";
    case D3DTOP_BLENDTEXTUREALPHA: return a1 + " * texel.a + " + a2 + " * (1.0 - texel.a)";
    case D3DTOP_BLENDFACTORALPHA: return a1 + " * u.textureFactor.a + " + a2 + " * (1.0 - u.textureFactor.a)";
    case D3DTOP_BLENDTEXTUREALPHAPM: return a1 + " + " + a2 + " * (1.0 - texel.a)";
    case D3DTOP_BLENDCURRENTALPHA: return a1 + " * current.a + " + a2 + " * (1.0 - current.a)";
    case D3DTOP_MODULATEALPHA_ADDCOLOR: return a1 + " + " + a1 + ".a * " + a2;
    case D3DTOP_MODULATECOLOR_ADDALPHA: return a1 + " * " + a2 + " + " + a1 + ".a";
    case D3DTOP_MODULATEINVALPHA_ADDCOLOR: return "(1.0 - " + a1 + ".a) * " + a2 + " + " + a1;
    case D3DTOP_MODULATEINVCOLOR_ADDALPHA: return "(1.0 - " + a1 + ") * " + a2 + " + " + a1 + ".a";
    case D3DTOP_DOTPRODUCT3: return "vec4(dot(" + a1 + ".rgb - 0.5, " + a2 + ".rgb - 0.5) * 4.0)";
    case D3DTOP_MULTIPLYADD: return a0 + " + " + a1 + " * " + a2;
    case D3DTOP_LERP: return a0 + " * " + a1 + " + (1.0 - " + a0 + ") * " + a2;
    default: return a1;
    }
}

// The stage cascade on the interpolated `diffuse` and `specular`, into `current`. With
// `explicitLod` (lines and points) the textures are read at level of detail 0, as the
// CPU backend reads them.
void writeStages(Writer &w, const FfpKey &key, bool explicitLod)
{
    w.line("vec4 current = diffuse, temp = vec4(0.0), texel = vec4(0.0), result;");
    // A bump-mapping stage's move of the next stage's coordinates, and its luminance.
    w.line("vec2 bump = vec2(0.0);");
    w.line("float luminance = 1.0;");
    for (unsigned s = 0; s < key.stageCount; ++s) {
        const StageKey &st = key.stages[s];
        const std::string n = std::to_string(s);
        // (Bump mapping moves a 2D texture's coordinates only.)
        const bool flat = st.textureKind == uint8_t(TextureKind::Flat);
        const bool bumped = s > 0 && flat && (key.stages[s - 1].colorOp == D3DTOP_BUMPENVMAP ||
                                              key.stages[s - 1].colorOp == D3DTOP_BUMPENVMAPLUMINANCE);
        if (st.sampled) {
            w.line("{");
            w.push();
            w.line("vec4 c = tex" + n + ";");
            if (st.projected && st.transformCount >= 2)
                w.line(std::string("float q = c.") + kComponents[st.transformCount - 1] + ";");
            else
                w.line("float q = 1.0;");
            w.line(flat ? "vec2 uv = c.xy * (q != 0.0 ? 1.0 / q : 0.0);" : "vec3 uv = c.xyz * (q != 0.0 ? 1.0 / q : 0.0);");
            if (st.textureKind == uint8_t(TextureKind::Depth)) { // uv.z, clamped (NaN as 0), the reference depth
                w.line("uv.z = uv.z >= 0.0 ? min(uv.z, 1.0) : 0.0;");
                w.line(std::string("texel = vec4(") + (explicitLod ? "textureLod(sampler" + n + ", uv, 0.0)" : "texture(sampler" + n + ", uv)") + ");");
            } else if (explicitLod)
                w.line("texel = textureLod(sampler" + n + ", uv" + (bumped ? " + bump" : "") + ", 0.0);");
            else if (bumped) // the level of detail of the coordinates before the move, as the CPU backend
                w.line("texel = textureGrad(sampler" + n + ", uv + bump, dFdx(uv), dFdy(uv));");
            else
                w.line("texel = texture(sampler" + n + ", uv);");
            w.pop();
            w.line("}");
        }
        if (bumped && key.stages[s - 1].colorOp == D3DTOP_BUMPENVMAPLUMINANCE) w.line("texel.rgb *= luminance;");
        if (st.colorOp == D3DTOP_BUMPENVMAP || st.colorOp == D3DTOP_BUMPENVMAPLUMINANCE) {
            // (du, dv) held biased in red and green (see signedFromBiased), through BUMPENVMAT.
            w.line("{");
            w.push();
            w.line("vec2 d = max((texel.rg * 255.0 - 128.0) / 127.0, vec2(-1.0));");
            w.line("vec4 m = u.bumpMatrix[" + n + "];");
            w.line("bump = vec2(d.x * m.x + d.y * m.z, d.x * m.y + d.y * m.w);");
            if (st.colorOp == D3DTOP_BUMPENVMAPLUMINANCE)
                w.line("luminance = sat(texel.b * u.bumpLuminance[" + n + "].x + u.bumpLuminance[" + n + "].y);");
            w.pop();
            w.line("}");
            continue; // no result: CURRENT and TEMP pass on, as the CPU backend
        } else {
            w.line("bump = vec2(0.0);");
        }
        const std::string c1 = argument(st.colorArg[0], s), c2 = argument(st.colorArg[1], s), c0 = argument(st.colorArg[2], s);
        w.line("result.rgb = sat(" + operation(st.colorOp, c1, c2, c0) + ").rgb;");
        if (st.colorOp == D3DTOP_DOTPRODUCT3) { // into alpha too
            w.line("result.a = result.r;");
        } else {
            uint8_t alphaOp = st.alphaOp;
            if (alphaOp >= D3DTOP_MODULATEALPHA_ADDCOLOR && alphaOp <= D3DTOP_MODULATEINVCOLOR_ADDALPHA)
                alphaOp = D3DTOP_SELECTARG1; // colour-only operations: as the CPU backend
            const std::string a1 = argument(st.alphaArg[0], s), a2 = argument(st.alphaArg[1], s),
                              a0 = argument(st.alphaArg[2], s);
            w.line("result.a = sat(" + operation(alphaOp, a1, a2, a0) + ").a;");
        }
        w.line(st.resultTemp ? "temp = result;" : "current = result;");
    }
}

// Flat shading keeps the first vertex's colours but not its fog: the factor (the specular
// alpha) is interpolated across the triangle, as Windows does (Wine's visual.c
// test_fog_interpolation), through a varying of its own. (Per-pixel table fog needs none;
// the geometry shader's lines and points keep the first vertex's.)
bool smoothFog(const ShaderKey &shader)
{
    return shader.flat && shader.raster == RasterRule::Vulkan && shader.vertex.fog && !shader.vertex.tableFog;
}

// D3D9's fog factor of `d` for a D3DFOGMODE (see fogFactor() in ffp_key.h).
std::string fogFactorGlsl(uint8_t mode, const std::string &d)
{
    std::string f = "1.0";
    if (mode == D3DFOG_LINEAR)
        f = "(u.fog.y != u.fog.x ? (u.fog.y - " + d + ") / (u.fog.y - u.fog.x) : 0.0)";
    else if (mode == D3DFOG_EXP)
        f = "exp(-u.fog.z * " + d + ")";
    else if (mode == D3DFOG_EXP2)
        f = "exp(-(u.fog.z * " + d + ") * (u.fog.z * " + d + "))";
    return "sat(" + f + ")";
}

// The alpha test on the output colour's alpha as a byte, against D3DRS_ALPHAREF.
void writeAlphaTest(Writer &w, uint8_t func)
{
    static const char *ops[] = {"", "false", "<", "==", "<=", ">", "!=", ">=", "true"};
    if (func == 0 || func == D3DCMP_ALWAYS) return;
    w.line("float alphaByte = floor(sat(outColor.a) * 255.0 + 0.5);");
    if (func == D3DCMP_NEVER) w.line("discard;");
    else w.line(std::string("if (!(alphaByte ") + ops[func] + " u.alphaTest.x)) discard;");
}

// The fragment shader's test of a line's or point's pixel against the user clip planes:
// `lo` and `hi` hold its distances (planes 0-3, 4-5).
void writeClipTest(Writer &w, uint8_t planes, const std::string &lo, const std::string &hi)
{
    static const char *kComponent[4] = {".x", ".y", ".z", ".w"};
    for (unsigned p = 0; p < kMaxClipPlanes; ++p)
        if (planes >> p & 1) w.line("if (!(" + (p < 4 ? lo : hi) + kComponent[p % 4] + " >= 0.0)) discard;");
}

} // namespace

std::string vertexShaderGlsl(const ShaderKey &shader)
{
    const FfpKey &key = shader.vertex;
    const bool raster = shader.raster != RasterRule::Vulkan; // the geometry shader takes flat shading
    const char *interpolation = shader.flat && !raster ? "flat " : "";
    std::string s = "#version 450\n";
    s += shader.uber ? "// d3d9emu fixed-function uber-shader\n" : "// d3d9emu fixed-function vertex shader\n";
    s += "layout(location = 0) in vec4 inPosition;\n";
    if (key.hasNormal) s += "layout(location = 1) in vec3 inNormal;\n";
    if (key.hasDiffuse) s += "layout(location = 2) in vec4 inDiffuse;\n";
    if (key.hasSpecular) s += "layout(location = 3) in vec4 inSpecular;\n";
    if (shader.pointSizeAttribute) s += "layout(location = " + std::to_string(kPointSizeLocation) + ") in float inPointSize;\n";
    unsigned setsRead = 0; // the vertex's texture coordinate sets the stages read
    for (unsigned i = 0; i < key.stageCount; ++i)
        if (key.stages[i].sampled && key.stages[i].texGen == 0 && key.stages[i].coordSize) setsRead |= 1u << key.stages[i].coordSet;
    for (unsigned set = 0; set < kMaxTextureStages; ++set)
        if (setsRead >> set & 1)
            s += "layout(location = " + std::to_string(kTexCoordLocation + set) + ") in vec4 inTex" + std::to_string(set) + ";\n";
    for (unsigned i = 0; i < key.stageCount; ++i)
        if (key.stages[i].sampled)
            s += "layout(location = " + std::to_string(7 + i) + ") out vec4 outTex" + std::to_string(i) + ";\n";
    s += std::string("layout(location = 0) ") + interpolation + "out vec4 outDiffuse;\n";
    s += std::string("layout(location = 1) ") + interpolation + "out vec4 outSpecular;\n";
    if (smoothFog(shader)) s += "layout(location = 4) out float outFog;\n";
    if (shader.perPixel) s += surfaceVaryings("out");
    if (raster) s += "layout(location = 6) out vec4 outScreen;\n";
    // Lines and outlines are cut at the near and far planes in the geometry shader.
    if (raster && !key.transformed) s += "layout(location = 5) out vec4 outClip;\n";
    // User clip planes: Vulkan's clip distances for what it rasterises, the distances at
    // the vertex for the geometry shader's lines and points (tested per pixel).
    const unsigned clipCount = unsigned(__builtin_popcount(key.clipPlanes));
    if (clipCount && !raster) s += "out float gl_ClipDistance[" + std::to_string(clipCount) + "];\n";
    if (clipCount && raster) s += "layout(location = 2) out vec4 outClipLo;\nlayout(location = 3) out vec4 outClipHi;\n";
    s += kUniformBlock;
    s += "void main() {\n";
    Writer w(shader.uber);
    // The vertex's colours, or D3D9's defaults: opaque white diffuse, zero specular.
    w.line(key.hasDiffuse ? "vec4 diffuse = inDiffuse;" : "vec4 diffuse = vec4(1.0);");
    w.line(key.hasSpecular ? "vec4 specular = inSpecular;" : "vec4 specular = vec4(0.0);");
    if (key.transformed) {
        // XYZRHW: a screen position; w = 1/rhw for perspective-correct colours.
        w.line("float rhw = inPosition.w;");
        w.line("float clipW = rhw > 0.0 && !isinf(1.0 / rhw) ? 1.0 / rhw : 1.0;");
        w.line("vec2 s = u.flags.w != 0 ? snap(inPosition.xy) : inPosition.xy;");
        w.line("gl_Position = screenToClip(s, inPosition.z * clipW, clipW);");
        if (raster) w.line("outScreen = inPosition;");
        w.line("outDiffuse = diffuse;");
        w.line("outSpecular = specular;");
    } else {
        w.line("vec4 position = inPosition;");
        w.line("vec4 clipPosition = u.worldViewProj * position;");
        w.line("gl_Position = d3d9ClipToVulkan(clipPosition);");
        if (raster) w.line("outScreen = d3d9Screen(clipPosition);");
        if (raster) w.line("outClip = clipPosition;");
        if (clipCount && raster) {
            w.line("outClipLo = clipPosition * mat4(u.clipPlanes[0], u.clipPlanes[1], u.clipPlanes[2], u.clipPlanes[3]);");
            w.line("outClipHi = vec4(dot(clipPosition, u.clipPlanes[4]), dot(clipPosition, u.clipPlanes[5]), 0.0, 0.0);");
        }
        for (unsigned p = 0, k = 0; p < kMaxClipPlanes && !raster; ++p)
            if (key.clipPlanes >> p & 1)
                w.line("gl_ClipDistance[" + std::to_string(k++) + "] = dot(clipPosition, u.clipPlanes[" + std::to_string(p) + "]);");
        if (shader.perPixel) { // lit in the fragment shader, from the interpolated surface
            writeSurface(w, key);
            w.line("surfacePosition = P;");
            w.line("surfaceNormal = N;");
            w.line("surfaceVertexDiffuse = diffuse;");
            w.line("surfaceVertexSpecular = specular;");
            w.line("outDiffuse = diffuse;");
            w.line("outSpecular = specular;");
        } else {
            if (w.begin(key.lighting, "(u.flags.z & 1) != 0")) {
                writeSurface(w, key);
                writeLightSum(w, key);
                w.line("outDiffuse = litDiffuse;");
                w.line("outSpecular = litSpecular;");
            }
            w.end();
            if (shader.uber || !key.lighting) { // unlit: the vertex's own colours
                if (shader.uber) {
                    w.line("else {");
                    w.push();
                }
                w.line("outDiffuse = diffuse;");
                w.line("outSpecular = specular;");
                if (shader.uber) {
                    w.pop();
                    w.line("}");
                }
            }
        }
    }
    for (unsigned i = 0; i < key.stageCount; ++i)
        if (key.stages[i].sampled) writeTexCoords(w, key, i);
    if (key.vertexFog) { // the factor into the specular alpha, from camera-space depth or distance
        w.line("{");
        w.push();
        w.line("vec3 fp = (u.worldView * vec4(inPosition.xyz, 1.0)).xyz;");
        // The camera-space depth's absolute value, as Windows takes it (test_negative_fixedfunction_fog).
        w.line(key.rangeFog ? "float fogDistance = length(fp);" : "float fogDistance = abs(fp.z);");
        w.line("outSpecular.a = " + fogFactorGlsl(key.vertexFog, "fogDistance") + ";");
        w.pop();
        w.line("}");
    }
    if (shader.pointSizeAttribute || shader.pointScale) { // pointSizeOf() in backend.h, per vertex
        w.line("{");
        w.push();
        w.line(shader.pointSizeAttribute ? "float size = inPointSize;" : "float size = u.pointRange.z;");
        if (shader.pointScale) {
            w.line("float d = length((u.worldView * vec4(inPosition.xyz, 1.0)).xyz);");
            w.line("size = u.viewport.w * size * sqrt(1.0 / (u.pointScale.x + u.pointScale.y * d + u.pointScale.z * d * d));");
        }
        w.line("if (!(size >= u.pointRange.x)) size = u.pointRange.x;");
        w.line("gl_PointSize = size > u.pointRange.y ? u.pointRange.y : size;");
        w.pop();
        w.line("}");
    } else {
        w.line("gl_PointSize = u.target.z;");
    }
    if (smoothFog(shader)) w.line("outFog = outSpecular.a;");
    s += w.text();
    s += "}\n";
    return s;
}

std::string fragmentShaderGlsl(const ShaderKey &shader)
{
    const char *interpolation = shader.flat ? "flat " : "";
    const FfpKey &key = shader.vertex;
    const bool raster = shader.raster != RasterRule::Vulkan;
    std::string s = "#version 450\n";
    s += "layout(location = 0) out vec4 outColor;\n";
    for (unsigned i = 0; i < key.stageCount; ++i) {
        if (!key.stages[i].sampled) continue;
        const std::string n = std::to_string(i);
        const uint8_t kind = key.stages[i].textureKind;
        const char *type = kind == uint8_t(TextureKind::Cube)     ? "samplerCube"
                           : kind == uint8_t(TextureKind::Volume) ? "sampler3D"
                           : kind == uint8_t(TextureKind::Depth)  ? "sampler2DShadow"
                                                                  : "sampler2D";
        s += "layout(set = 1, binding = " + n + ") uniform " + type + " sampler" + n + ";\n";
        if (raster) // both ends of the line (the point), from the geometry shader
            s += "layout(location = " + std::to_string(6 + 2 * i) + ") flat in vec4 primTexA" + n + ";\n" +
                 "layout(location = " + std::to_string(7 + 2 * i) + ") flat in vec4 primTexB" + n + ";\n";
        else
            s += "layout(location = " + std::to_string(7 + i) + ") in vec4 inTex" + n + ";\n";
    }
    Writer w(shader.uber);
    if (shader.raster != RasterRule::Vulkan) {
        s += rasterVaryings("in");
        if (key.clipPlanes) s += clipVaryings("in");
        s += kUniformBlock;
        if (shader.raster == RasterRule::PointFill) {
            w.line("vec4 litDiffuse = primDiffuseA;");
            w.line("vec4 litSpecular = primSpecularA;");
            w.line("gl_FragDepth = primScreenA.z;");
            w.line("float fogZ = primScreenA.z, fogW = primScreenA.w != 0.0 ? 1.0 / primScreenA.w : 0.0;");
            for (unsigned i = 0; i < key.stageCount; ++i)
                if (key.stages[i].sampled) w.line("vec4 tex" + std::to_string(i) + " = primTexA" + std::to_string(i) + ";");
            writeClipTest(w, key.clipPlanes, "primClipLoA", "primClipHiA");
        } else {
            // The CPU backend's line rule, with its float arithmetic: the pixels from the
            // first centre at or after the start along the major axis, to the last before
            // the end (or at it, with D3DRS_LASTPIXEL), the minor coordinate rounded.
            w.line("vec2 pixel = gl_FragCoord.xy - 0.5;");
            w.line("vec4 a = primScreenA, b = primScreenB;");
            w.line("precise float dx = b.x - a.x, dy = b.y - a.y;");
            w.line("bool xMajor = abs(dx) >= abs(dy);");
            w.line("float major0 = xMajor ? a.x : a.y, major1 = xMajor ? b.x : b.y;");
            w.line("precise float len = major1 - major0;");
            w.line("if (len == 0.0 || isinf(len) || isnan(len)) discard;");
            w.line("float dir = len > 0.0 ? 1.0 : -1.0;");
            w.line("float start = major0, end = major1;");
            if (key.clipPlanes) {
                // The user clip planes cut the line where they cross it, as the CPU backend
                // clips it: the line rule then runs on the part left (its last pixel too).
                // The distances are linear in clip space: weighted by 1/w on the screen.
                w.line("float t0 = 0.0, t1 = 1.0;");
                w.line("vec4 loA = primClipLoA * a.w, loB = primClipLoB * b.w, hiA = primClipHiA * a.w, hiB = primClipHiB * b.w;");
                static const char *kComponent[4] = {".x", ".y", ".z", ".w"};
                for (unsigned p = 0; p < kMaxClipPlanes; ++p) {
                    if (!(key.clipPlanes >> p & 1)) continue;
                    const std::string eA = std::string(p < 4 ? "loA" : "hiA") + kComponent[p % 4];
                    const std::string eB = std::string(p < 4 ? "loB" : "hiB") + kComponent[p % 4];
                    w.line("if (!(" + eA + " >= 0.0) && !(" + eB + " >= 0.0)) discard;");
                    w.line("if (!(" + eA + " >= 0.0)) t0 = max(t0, " + eA + " / (" + eA + " - " + eB + "));");
                    w.line("else if (!(" + eB + " >= 0.0)) t1 = min(t1, " + eA + " / (" + eA + " - " + eB + "));");
                }
                w.line("if (!(t0 <= t1)) discard;");
                w.line("if (t0 > 0.0) start = major0 + len * t0;");
                w.line("if (t1 < 1.0) end = major0 + len * t1;");
            }
            w.line("float first = len > 0.0 ? ceil(start - 0.5) : floor(start + 0.5);");
            w.line("float last = (len > 0.0 ? ceil(end - 0.5) - 1.0 : floor(end + 0.5) + 1.0) + (u.depth.z != 0.0 ? dir : 0.0);");
            w.line("float count = (last - first) * dir;");
            w.line("float m = xMajor ? pixel.x : pixel.y;");
            w.line("if (!(count >= 0.0) || (m - first) * dir < 0.0 || (last - m) * dir < 0.0) discard;");
            w.line("precise float t = (m - major0) / len;");
            w.line("precise float minor = xMajor ? a.y + dy * t : a.x + dx * t;");
            w.line("if (floor(minor + 0.5) != (xMajor ? pixel.y : pixel.x)) discard;");
            w.line("float r = a.w + (b.w - a.w) * t;");
            w.line("float inv = r != 0.0 ? 1.0 / r : 0.0;");
            w.line("vec4 litDiffuse = (primDiffuseA * a.w + (primDiffuseB * b.w - primDiffuseA * a.w) * t) * inv;");
            w.line("vec4 litSpecular = (primSpecularA * a.w + (primSpecularB * b.w - primSpecularA * a.w) * t) * inv;");
            for (unsigned i = 0; i < key.stageCount; ++i)
                if (key.stages[i].sampled) {
                    const std::string n = std::to_string(i);
                    w.line("vec4 tex" + n + " = (primTexA" + n + " * a.w + (primTexB" + n + " * b.w - primTexA" + n +
                           " * a.w) * t) * inv;");
                }
            w.line("gl_FragDepth = a.z + (b.z - a.z) * t;");
            w.line("float fogZ = gl_FragDepth, fogW = inv;");
        }
    } else if (shader.perPixel) {
        // D3D9EMU_LIGHTING=per-pixel: the vertex lighting at each pixel, on the interpolated
        // surface with the normal renormalised (interpolation shortens it).
        s += surfaceVaryings("in");
        s += kUniformBlock;
        w.line("vec3 P = surfacePosition;");
        w.line("float n2 = dot(surfaceNormal, surfaceNormal);");
        w.line("vec3 N = surfaceNormal * (n2 > 0.0 ? inversesqrt(n2) : 0.0);");
        w.line("vec4 diffuse = surfaceVertexDiffuse;");
        w.line("vec4 specular = surfaceVertexSpecular;");
        writeLightSum(w, shader.vertex);
    } else {
        s += std::string("layout(location = 0) ") + interpolation + "in vec4 inDiffuse;\n";
        s += std::string("layout(location = 1) ") + interpolation + "in vec4 inSpecular;\n";
        if (smoothFog(shader)) s += "layout(location = 4) in float inFog;\n";
        w.line("vec4 litDiffuse = inDiffuse;");
        w.line("vec4 litSpecular = inSpecular;");
        // The fog factor in the specular alpha is interpolated in flat shading too, for the
        // stages that read it as for fog (as on the CPU backend).
        if (smoothFog(shader)) w.line("litSpecular.a = inFog;");
        for (unsigned i = 0; i < key.stageCount; ++i)
            if (key.stages[i].sampled)
                w.line("vec4 tex" + std::to_string(i) + " = " +
                       (shader.pointSprite ? std::string("vec4(gl_PointCoord, 0.0, 1.0)") : "inTex" + std::to_string(i)) + ";");
    }
    if (key.stageCount) {
        w.line("vec4 diffuse = litDiffuse, specular = litSpecular;");
        writeStages(w, key, raster);
        w.line("litDiffuse = current;");
    }
    // Specular is added after diffuse (after the texture stages, when there are some).
    w.line("outColor = litDiffuse;");
    if (w.begin(shader.addSpecular, "(u.flags.z & 16) != 0"))
        w.line("outColor = clamp(litDiffuse + vec4(litSpecular.rgb, 0.0), 0.0, 1.0);");
    w.end();
    if (key.fog) { // after specular, D3D9's fog colour by the factor
        if (!raster) w.line("float fogZ = gl_FragCoord.z, fogW = 1.0 / gl_FragCoord.w;");
        w.line("float fogF = " + (key.tableFog ? fogFactorGlsl(key.tableFog, key.wFog ? "fogW" : "fogZ")
                                               : std::string(smoothFog(shader) ? "sat(inFog)" : "sat(litSpecular.a)")) + ";");
        w.line("outColor.rgb = fogF * sat(outColor).rgb + (1.0 - fogF) * u.fogColor.rgb;");
    }
    writeAlphaTest(w, shader.alphaFunc);
    // The default path declares no uniforms unless something reads them.
    const bool readsUniforms = (shader.uber && !shader.perPixel) || key.stageCount || shader.alphaFunc || key.fog;
    if (readsUniforms && !shader.perPixel && !raster) s += kUniformBlock;
    s += "void main() {\n" + w.text() + "}\n";
    return s;
}

std::string geometryShaderGlsl(const ShaderKey &shader)
{
    const bool lines = shader.raster == RasterRule::Lines;
    std::string s = "#version 450\n";
    s += lines ? "layout(lines) in;\n" : "layout(triangles) in;\n";
    s += "layout(triangle_strip, max_vertices = 12) out;\n";
    s += "layout(location = 0) in vec4 inDiffuse[];\n";
    s += "layout(location = 1) in vec4 inSpecular[];\n";
    s += "layout(location = 6) in vec4 inScreen[];\n";
    s += rasterVaryings("out");
    const FfpKey &key = shader.vertex;
    if (!key.transformed) s += "layout(location = 5) in vec4 inClip[];\n";
    // Each sampled stage's coordinates at both ends: taken in line() and point(), written in emitRect().
    std::string take, takePoint, emit;
    for (unsigned i = 0; i < key.stageCount; ++i) {
        if (!key.stages[i].sampled) continue;
        const std::string n = std::to_string(i);
        s += "layout(location = " + std::to_string(7 + i) + ") in vec4 inTex" + n + "[];\n";
        s += "layout(location = " + std::to_string(6 + 2 * i) + ") flat out vec4 primTexA" + n + ";\n";
        s += "layout(location = " + std::to_string(7 + 2 * i) + ") flat out vec4 primTexB" + n + ";\n";
        s += "vec4 tA" + n + ", tB" + n + ";\n";
        take += " tA" + n + " = at(inTex" + n + "[i], inTex" + n + "[j], t0); tB" + n + " = at(inTex" + n + "[i], inTex" + n +
                "[j], t1);";
        takePoint += " tA" + n + " = tB" + n + " = inTex" + n + "[i];";
        emit += " primTexA" + n + " = tA" + n + "; primTexB" + n + " = tB" + n + ";";
    }
    if (key.clipPlanes) { // the clip distances at both ends, for the fragment shader's test
        s += "layout(location = 2) in vec4 inClipLo[];\nlayout(location = 3) in vec4 inClipHi[];\n";
        s += clipVaryings("out");
        s += "vec4 cLoA, cHiA, cLoB, cHiB;\n";
        take += " cLoA = at(inClipLo[i], inClipLo[j], t0); cHiA = at(inClipHi[i], inClipHi[j], t0);"
                " cLoB = at(inClipLo[i], inClipLo[j], t1); cHiB = at(inClipHi[i], inClipHi[j], t1);";
        takePoint += " cLoA = cLoB = inClipLo[i]; cHiA = cHiB = inClipHi[i];";
        emit += " primClipLoA = cLoA; primClipHiA = cHiA; primClipLoB = cLoB; primClipHiB = cHiB;";
    }
    s += kUniformBlock;
    s += R"(vec4 dA, sA, dB, sB, pA, pB;
// A rectangle of whole pixels, lo to hi (exclusive) in framebuffer pixel coordinates, cut to
// the target (a line's far end may lie millions of pixels away).
void emitRect(vec2 lo, vec2 hi) {
    lo = max(lo, vec2(0.0));
    hi = min(hi, 2.0 / u.target.xy);
    if (any(lessThanEqual(hi, lo))) return;
    for (int i = 0; i < 4; ++i) {
        vec2 corner = vec2((i & 1) != 0 ? hi.x : lo.x, (i & 2) != 0 ? hi.y : lo.y);
        gl_Position = vec4(corner * u.target.xy - 1.0, 0.5, 1.0);
        primDiffuseA = dA; primSpecularA = sA; primDiffuseB = dB; primSpecularB = sB;
        primScreenA = pA; primScreenB = pB;)" + emit + R"(
        EmitVertex();
    }
    EndPrimitive();
}
bool drawable(vec4 p) { return p.w != 0.0 && !any(isnan(p)) && !any(isinf(p)); }
// The point at t from a to b (t 0 and 1 the ends themselves, whatever the other end holds).
vec4 at(vec4 a, vec4 b, float t) { return t <= 0.0 ? a : (t >= 1.0 ? b : mix(a, b, t)); }
)";
    // The part [t0, t1] of a line inside the near and far planes (0 <= z <= w), as the CPU
    // backend clips lines: the ends of a line or an outline's edge that cross them move to
    // where they cross (pre-transformed vertices are not clipped).
    if (key.transformed)
        s += "bool cut(int i, int j, inout float t0, inout float t1) { return true; }\n";
    else
        s += R"(bool cut(int i, int j, inout float t0, inout float t1) {
    vec4 a = inClip[i], b = inClip[j];
    for (int p = 0; p < 2; ++p) {
        float da = p == 0 ? a.z : a.w - a.z, db = p == 0 ? b.z : b.w - b.z;
        if (!(da >= 0.0) && !(db >= 0.0)) return false;
        if (!(da >= 0.0)) t0 = max(t0, da / (da - db));
        else if (!(db >= 0.0)) t1 = min(t1, da / (da - db));
    }
    return t0 <= t1;
}
vec4 screenOfCut(vec4 c) { c.z = clamp(c.z, 0.0, c.w); return d3d9Screen(c); }
)";
    // Flat shading: the first vertex's colours for the whole primitive.
    s += std::string("int colourOf(int i) { return ") + (shader.flat ? "0" : "i") + "; }\n";
    s += R"(void line(int i, int j) {
    float t0 = 0.0, t1 = 1.0;
    if (!cut(i, j, t0, t1)) return;)" + std::string(key.transformed ? R"(
    pA = inScreen[i]; pB = inScreen[j];)" : R"(
    pA = t0 > 0.0 ? screenOfCut(at(inClip[i], inClip[j], t0)) : inScreen[i];
    pB = t1 < 1.0 ? screenOfCut(at(inClip[i], inClip[j], t1)) : inScreen[j];)") + R"(
    if (!drawable(pA) || !drawable(pB)) return;
    int ci = colourOf(i), cj = colourOf(j);
    dA = at(inDiffuse[ci], inDiffuse[cj], t0); sA = at(inSpecular[ci], inSpecular[cj], t0);
    dB = at(inDiffuse[ci], inDiffuse[cj], t1); sB = at(inSpecular[ci], inSpecular[cj], t1);)" + take + R"(
    emitRect(floor(min(pA.xy, pB.xy)) - 1.0, floor(max(pA.xy, pB.xy)) + 2.0);
}
void point(int i) {
    pA = pB = inScreen[i];
    if (!drawable(pA)) return;
    dA = dB = inDiffuse[colourOf(i)]; sA = sB = inSpecular[colourOf(i)];)" + takePoint + R"(
    float halfSize = u.target.z * 0.5;
    emitRect(ceil(pA.xy - halfSize), ceil(pA.xy + halfSize));
}
)";
    if (!lines)
        s += std::string(R"(// D3D9's culling of the triangle whose outline or corners are drawn: by its area on
// the screen, or, when a corner lies outside the near or far plane, by the orientation of
// (x, y, w) in clip space, which is that of the part in front (the screen's y points down).
bool visible() {
    vec4 a = inScreen[0], b = inScreen[1], c = inScreen[2];
    float area = (c.x - b.x) * (a.y - b.y) - (c.y - b.y) * (a.x - b.x);)") + (key.transformed ? "" : R"(
    if (a.w == 0.0 || b.w == 0.0 || c.w == 0.0)
        area = -determinant(mat3(inClip[0].xyw, inClip[1].xyw, inClip[2].xyw));)") + R"(
    int cull = int(u.depth.w);
    if (area == 0.0) return false;
    return cull == 3 ? area > 0.0 : (cull == 2 ? area < 0.0 : true);
}
)";
    s += R"(void main() {
)";
    if (lines) s += "    line(0, 1);\n";
    else if (shader.raster == RasterRule::Wireframe) s += "    if (visible()) { line(0, 1); line(1, 2); line(2, 0); }\n";
    else s += "    if (visible()) { point(0); point(1); point(2); }\n";
    s += "}\n";
    return s;
}

} // namespace d3d9emu::backend::vk
