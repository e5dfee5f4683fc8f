#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace conformance {

namespace {

using nlohmann::json;

// JSON has no NaN or infinity: scenes spell them as the strings "nan", "inf", "-inf".
double number(const json &j)
{
    if (j.is_string()) {
        const std::string s = j.get<std::string>();
        if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
        if (s == "inf") return std::numeric_limits<double>::infinity();
        if (s == "-inf") return -std::numeric_limits<double>::infinity();
        throw std::runtime_error("not a number: " + s);
    }
    return j.get<double>();
}

Rgba rgba(const json &j)
{
    Rgba c;
    c.r = number(j.at(0));
    c.g = number(j.at(1));
    c.b = number(j.at(2));
    c.a = j.size() > 3 ? number(j.at(3)) : 1.0;
    return c;
}

void vec3(const json &j, double out[3])
{
    for (int i = 0; i < 3; ++i) out[i] = number(j.at(i));
}

void matrix(const json &j, double out[16])
{
    if (j.size() != 16) throw std::runtime_error("a matrix needs 16 numbers");
    for (int i = 0; i < 16; ++i) out[i] = number(j.at(i));
}

Light light(const json &j)
{
    Light l;
    l.index = j.value("index", 0u);
    l.type = j.value("type", 3);
    if (j.contains("diffuse")) l.diffuse = rgba(j["diffuse"]);
    if (j.contains("specular")) l.specular = rgba(j["specular"]);
    if (j.contains("ambient")) l.ambient = rgba(j["ambient"]);
    if (j.contains("position")) vec3(j["position"], l.position);
    if (j.contains("direction")) vec3(j["direction"], l.direction);
    l.range = j.value("range", 0.0);
    l.falloff = j.value("falloff", 0.0);
    if (j.contains("attenuation")) vec3(j["attenuation"], l.attenuation);
    l.theta = j.value("theta", 0.0);
    l.phi = j.value("phi", 0.0);
    l.enabled = j.value("enabled", true);
    return l;
}

std::vector<Light> lights(const json &j)
{
    std::vector<Light> out;
    for (const json &l : j) out.push_back(light(l));
    return out;
}

// Level 0 of a texture too large to list texel by texel, as Wine's texture_transform_flags_test
// fills its X8R8G8B8 textures: "uv_gradient" has red y / height and green x / width, "xyz_gradient"
// (a volume) red x / (width - 1), green y / (height - 1), blue z / (depth - 1), each truncated.
std::vector<uint32_t> pattern(const std::string &name, const Texture &t)
{
    if (name != "uv_gradient" && name != "xyz_gradient") throw std::runtime_error("unknown texture pattern " + name);
    const int depth = std::max(1, t.depth);
    std::vector<uint32_t> texels;
    texels.reserve(size_t(t.width) * t.height * depth);
    auto byte = [](double f) { return uint32_t(uint8_t(f * 255.0)); };
    for (int z = 0; z < depth; ++z)
        for (int y = 0; y < t.height; ++y)
            for (int x = 0; x < t.width; ++x) {
                if (name == "uv_gradient")
                    texels.push_back(0xFF000000u | byte(double(y) / t.height) << 16 | byte(double(x) / t.width) << 8);
                else
                    texels.push_back(0xFF000000u | byte(float(x) / (t.width - 1)) << 16 |
                                     byte(float(y) / (t.height - 1)) << 8 | byte(float(z) / (depth - 1)));
            }
    return texels;
}


// A scene from its JSON; throws on a missing or ill-typed field.
Scene sceneOf(const json &j)
{
    Scene s;
    {
        s.name = j.at("name").get<std::string>();
        s.category = j.value("category", "ffp");
        s.note = j.value("note", "");
        s.width = j.at("size").at(0).get<int>();
        s.height = j.at("size").at(1).get<int>();
        s.clearColor = j.value("clear", 0xFF000000u);
        const json &f = j.at("fvf");
        s.transformed = f.value("xyzrhw", false);
        s.hasNormal = f.value("normal", false);
        s.hasDiffuse = f.value("diffuse", false);
        s.hasSpecular = f.value("specular", false);
        s.hasPointSize = f.value("psize", false);
        s.texCoords = f.value("tex", 0);
        s.primitive = j.value("primitive", "trianglelist");
        for (const json &v : j.at("vertices")) {
            Vertex x;
            const json &p = v.at("p");
            for (size_t i = 0; i < p.size() && i < 4; ++i) x.position[i] = number(p[i]);
            if (v.contains("n"))
                for (int i = 0; i < 3; ++i) x.normal[i] = number(v["n"].at(i));
            x.diffuse = v.value("d", 0xFFFFFFFFu);
            x.specular = v.value("s", 0u);
            if (v.contains("t"))
                for (size_t i = 0; i < v["t"].size() && i < 4; ++i) x.tex[i] = number(v["t"][i]);
            x.pointSize = v.value("ps", 1.0);
            if (v.contains("b"))
                for (size_t i = 0; i < v["b"].size() && i < 3; ++i) x.weights[i] = number(v["b"][i]);
            s.vertices.push_back(x);
        }
        if (j.contains("indices")) s.indices = j["indices"].get<std::vector<uint32_t>>();
        s.streams = j.value("streams", "");
        s.stateBlock = j.value("state_block", "");
        if (j.contains("blend_matrices"))
            for (const json &m : j["blend_matrices"]) {
                std::array<double, 16> x{};
                for (size_t i = 0; i < 16; ++i) x[i] = number(m.at(i));
                s.blendMatrices.push_back(x);
            }
        if (j.contains("clipPlanes"))
            for (const json &p : j["clipPlanes"]) {
                std::array<double, 4> plane{};
                for (size_t i = 0; i < 4; ++i) plane[i] = number(p.at(i));
                s.clipPlanes.push_back(plane);
            }
        if (j.contains("texts"))
            for (const json &t : j["texts"]) {
                Text x;
                x.face = t.at("face").get<std::string>();
                x.text = t.at("text").get<std::string>();
                x.height = t.at("height").get<int>();
                x.weight = t.value("weight", 400);
                x.italic = t.value("italic", false);
                x.x = t.at("at").at(0).get<int>();
                x.y = t.at("at").at(1).get<int>();
                x.color = t.value("color", 0xFFFFFFFFu);
                s.texts.push_back(x);
            }
        if (j.contains("d3dx")) {
            s.d3dxShape = j["d3dx"].at("shape").get<std::string>();
            s.d3dxArgs = j["d3dx"].value("args", std::vector<double>());
        }
        matrix(j.at("world"), s.world);
        matrix(j.at("view"), s.view);
        matrix(j.at("projection"), s.projection);
        if (j.contains("lights")) s.lights = lights(j["lights"]);
        if (j.contains("frames"))
            for (const json &fr : j["frames"]) s.frames.push_back(Frame{lights(fr.at("lights"))});
        if (j.contains("material")) {
            const json &m = j["material"];
            s.material.diffuse = rgba(m.at("diffuse"));
            s.material.ambient = rgba(m.at("ambient"));
            s.material.specular = rgba(m.at("specular"));
            s.material.emissive = rgba(m.at("emissive"));
            s.material.power = m.at("power").get<double>();
        }
        if (j.contains("states"))
            for (auto &[name, value] : j["states"].items()) s.renderStates[name] = value.get<uint32_t>();
        if (j.contains("ideal_cylinder")) {
            s.idealRadius = j["ideal_cylinder"].at("radius").get<double>();
            s.idealHalfHeight = j["ideal_cylinder"].at("half_height").get<double>();
        }
        if (j.contains("textures"))
            for (const json &t : j["textures"]) {
                Texture x;
                x.stage = t.value("stage", 0);
                x.format = t.value("format", "A8R8G8B8");
                x.width = t.at("size").at(0).get<int>();
                x.height = t.at("size").at(1).get<int>();
                x.cube = t.value("cube", false);
                x.lod = t.value("lod", 0);
                if (t.at("size").size() > 2) x.depth = t.at("size").at(2).get<int>();
                if (t.contains("drawn")) x.drawn = std::make_shared<Scene>(sceneOf(t["drawn"]));
                else if (t.contains("pattern")) x.levels.push_back(pattern(t["pattern"].get<std::string>(), x));
                else
                    for (const json &level : t.at("levels")) x.levels.push_back(level.get<std::vector<uint32_t>>());
                s.textures.push_back(x);
            }
        auto stateList = [&](const char *key, std::vector<std::map<std::string, uint32_t>> &out) {
            if (!j.contains(key)) return;
            for (const json &stage : j[key]) {
                std::map<std::string, uint32_t> m;
                for (auto &[name, value] : stage.items()) m[name] = value.get<uint32_t>();
                out.push_back(m);
            }
        };
        stateList("stages", s.stages);
        stateList("samplers", s.samplers);
        if (j.contains("texture_matrix")) matrix(j["texture_matrix"], s.textureMatrix);
        s.tolerance = j.value("tolerance", 1.0);
        for (const json &p : j.value("probes", json::array()))
            s.probes.push_back(Probe{p.at(0).get<int>(), p.at(1).get<int>(), p.at(2).get<uint32_t>(), p.at(3).get<int>()});
        s.source = j.value("source", "");
        s.probeAlpha = j.value("probe_alpha", false);
        s.exactCoverage = j.value("exact_coverage", true);
    }
    return s;
}

} // namespace

Scene loadScene(const std::string &path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    try {
        return sceneOf(json::parse(in));
    } catch (const std::exception &e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

} // namespace conformance
