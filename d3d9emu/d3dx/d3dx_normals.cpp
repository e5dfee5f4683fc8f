// D3DXComputeNormals: a vertex's normal is the sum of the unit normals of the faces around
// it, each weighted by the face's angle at that corner, then normalised (Windows' answers in
// Wine's d3dx9 mesh tests are those of this weighting). Without adjacency a vertex gathers
// only the faces that index it; with adjacency the vertices joined by the mesh's point reps
// share one normal. Written through ID3DXBaseMesh alone, so any mesh of ours works.
#include <d3dx9.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace {

struct Vec3 {
    float x, y, z;
};

Vec3 sub(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

// The unit vector along v, or nothing (false) where v has no length to divide by.
bool normalised(Vec3 v, Vec3 &out)
{
    const float length = std::sqrt(dot(v, v));
    if (!(length > 0.0f) || !std::isfinite(length)) return false;
    out = {v.x / length, v.y / length, v.z / length};
    return true;
}

const D3DVERTEXELEMENT9 *findElement(const D3DVERTEXELEMENT9 *decl, BYTE usage)
{
    for (; decl->Stream != 0xFF; ++decl)
        if (decl->Usage == usage && decl->UsageIndex == 0) return decl;
    return nullptr;
}

// A position of one to four floats, read as x, y, z with the missing ones 0 (and w unused).
Vec3 readPosition(const BYTE *vertex, BYTE type)
{
    float f[3] = {0.0f, 0.0f, 0.0f};
    std::memcpy(f, vertex, sizeof(float) * (type == D3DDECLTYPE_FLOAT1 ? 1 : type == D3DDECLTYPE_FLOAT2 ? 2 : 3));
    return {f[0], f[1], f[2]};
}

} // namespace

extern "C" {

HRESULT WINAPI D3DXComputeNormals(ID3DXBaseMesh *mesh, const DWORD *adjacency)
{
    if (!mesh) return D3DERR_INVALIDCALL;
    D3DVERTEXELEMENT9 decl[MAX_FVF_DECL_SIZE];
    if (FAILED(mesh->GetDeclaration(decl))) return D3DERR_INVALIDCALL;
    const D3DVERTEXELEMENT9 *position = findElement(decl, D3DDECLUSAGE_POSITION);
    const D3DVERTEXELEMENT9 *normal = findElement(decl, D3DDECLUSAGE_NORMAL);
    // Windows takes positions of one to four floats and normals of three or four.
    if (!position || position->Type > D3DDECLTYPE_FLOAT4) return D3DERR_INVALIDCALL;
    if (!normal || (normal->Type != D3DDECLTYPE_FLOAT3 && normal->Type != D3DDECLTYPE_FLOAT4))
        return D3DERR_INVALIDCALL;

    const DWORD vertexCount = mesh->GetNumVertices(), faceCount = mesh->GetNumFaces();
    const DWORD stride = mesh->GetNumBytesPerVertex();
    std::vector<DWORD> pointReps(vertexCount);
    if (adjacency) {
        if (FAILED(mesh->ConvertAdjacencyToPointReps(adjacency, pointReps.data()))) return D3DERR_INVALIDCALL;
        for (DWORD v = 0; v < vertexCount; ++v)
            if (pointReps[v] >= vertexCount) pointReps[v] = v;
    } else {
        for (DWORD v = 0; v < vertexCount; ++v) pointReps[v] = v;
    }

    std::vector<DWORD> indices(faceCount * 3);
    void *indexData = nullptr;
    if (FAILED(mesh->LockIndexBuffer(D3DLOCK_READONLY, &indexData))) return D3DERR_INVALIDCALL;
    for (size_t i = 0; i < indices.size(); ++i)
        indices[i] = (mesh->GetOptions() & D3DXMESH_32BIT) ? static_cast<const DWORD *>(indexData)[i]
                                                           : static_cast<const WORD *>(indexData)[i];
    mesh->UnlockIndexBuffer();

    BYTE *vertices = nullptr;
    if (FAILED(mesh->LockVertexBuffer(0, reinterpret_cast<void **>(&vertices)))) return D3DERR_INVALIDCALL;
    std::vector<Vec3> sums(vertexCount, Vec3{0.0f, 0.0f, 0.0f});
    for (DWORD face = 0; face < faceCount; ++face) {
        const DWORD *corner = &indices[face * 3];
        if (corner[0] >= vertexCount || corner[1] >= vertexCount || corner[2] >= vertexCount) continue;
        Vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = readPosition(vertices + corner[k] * stride + position->Offset, position->Type);
        Vec3 faceNormal;
        // A face without area has no normal, and adds nothing.
        if (!normalised(cross(sub(p[1], p[0]), sub(p[2], p[0])), faceNormal)) continue;
        for (int k = 0; k < 3; ++k) {
            Vec3 toNext, toPrevious;
            if (!normalised(sub(p[(k + 1) % 3], p[k]), toNext) || !normalised(sub(p[(k + 2) % 3], p[k]), toPrevious))
                continue;
            const float angle = std::acos(std::fmax(-1.0f, std::fmin(1.0f, dot(toNext, toPrevious))));
            Vec3 &sum = sums[pointReps[corner[k]]];
            sum = {sum.x + faceNormal.x * angle, sum.y + faceNormal.y * angle, sum.z + faceNormal.z * angle};
        }
    }
    for (DWORD v = 0; v < vertexCount; ++v) {
        Vec3 n{0.0f, 0.0f, 0.0f};
        normalised(sums[pointReps[v]], n);
        float written[4] = {n.x, n.y, n.z, 1.0f};
        std::memcpy(vertices + v * stride + normal->Offset, written,
                    sizeof(float) * (normal->Type == D3DDECLTYPE_FLOAT4 ? 4 : 3));
    }
    mesh->UnlockVertexBuffer();
    return D3D_OK;
}

} // extern "C"
