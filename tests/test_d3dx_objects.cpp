// ID3DXMatrixStack as D3DX documents it (and as Windows answers in Wine's d3dx9 tests: the
// top of a new or emptied stack is the identity, popping the last entry succeeds), and
// ID3DXBuffer.
#include <d3dx9.h>

#include <gtest/gtest.h>

#include <cstring>

namespace {

D3DXMATRIX numbered(float first)
{
    D3DXMATRIX m;
    for (int i = 0; i < 16; ++i) (&m._11)[i] = first + float(i);
    return m;
}

bool same(const D3DXMATRIX &a, const D3DXMATRIX &b) { return std::memcmp(&a, &b, sizeof(D3DXMATRIX)) == 0; }

} // namespace

TEST(D3DXMatrixStack, PushDuplicatesPopRestoresAndTheLastPopLeavesTheIdentity)
{
    ID3DXMatrixStack *stack = nullptr;
    ASSERT_EQ(D3DXCreateMatrixStack(0, &stack), D3D_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));
    EXPECT_EQ(stack->Pop(), D3D_OK); // the only entry: still the identity
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));

    const D3DXMATRIX a = numbered(1.0f), b = numbered(17.0f);
    EXPECT_EQ(stack->Push(), D3D_OK);
    EXPECT_EQ(stack->LoadMatrix(&a), D3D_OK);
    EXPECT_EQ(stack->Push(), D3D_OK);
    EXPECT_TRUE(same(*stack->GetTop(), a)); // Push duplicates the top
    EXPECT_EQ(stack->LoadMatrix(&b), D3D_OK);
    EXPECT_EQ(stack->Push(), D3D_OK);
    EXPECT_EQ(stack->LoadIdentity(), D3D_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));
    EXPECT_EQ(stack->Pop(), D3D_OK);
    EXPECT_TRUE(same(*stack->GetTop(), b));
    EXPECT_EQ(stack->Pop(), D3D_OK);
    EXPECT_TRUE(same(*stack->GetTop(), a));
    EXPECT_EQ(stack->Pop(), D3D_OK);
    EXPECT_TRUE(D3DXMatrixIsIdentity(stack->GetTop()));
    EXPECT_EQ(stack->LoadMatrix(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(stack->MultMatrix(nullptr), D3DERR_INVALIDCALL);
    EXPECT_EQ(stack->RotateAxis(nullptr, 1.0f), D3DERR_INVALIDCALL);
    EXPECT_EQ(stack->Release(), 0u);
    EXPECT_EQ(D3DXCreateMatrixStack(0, nullptr), D3DERR_INVALIDCALL);
}

// The plain calls multiply on the right (top * M), the Local ones on the left (M * top).
TEST(D3DXMatrixStack, PlainCallsMultiplyOnTheRightAndLocalOnesOnTheLeft)
{
    ID3DXMatrixStack *stack = nullptr;
    ASSERT_EQ(D3DXCreateMatrixStack(0, &stack), D3D_OK);
    const D3DXMATRIX a = numbered(1.0f), b = numbered(-3.0f);
    D3DXMATRIX expected;

    stack->LoadMatrix(&a);
    stack->MultMatrix(&b);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &a, &b)));
    stack->LoadMatrix(&a);
    stack->MultMatrixLocal(&b);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &b, &a)));

    D3DXMATRIX t, s, r;
    D3DXMatrixTranslation(&t, 1.0f, 2.0f, 3.0f);
    D3DXMatrixScaling(&s, 2.0f, 3.0f, 4.0f);
    stack->LoadMatrix(&a);
    stack->Translate(1.0f, 2.0f, 3.0f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &a, &t)));
    stack->LoadMatrix(&a);
    stack->TranslateLocal(1.0f, 2.0f, 3.0f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &t, &a)));
    stack->LoadMatrix(&a);
    stack->Scale(2.0f, 3.0f, 4.0f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &a, &s)));
    stack->LoadMatrix(&a);
    stack->ScaleLocal(2.0f, 3.0f, 4.0f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &s, &a)));
    const D3DXVECTOR3 axis(0.0f, 1.0f, 0.0f);
    D3DXMatrixRotationAxis(&r, &axis, 0.7f);
    stack->LoadMatrix(&a);
    stack->RotateAxis(&axis, 0.7f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &a, &r)));
    stack->LoadMatrix(&a);
    stack->RotateAxisLocal(&axis, 0.7f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &r, &a)));
    D3DXMatrixRotationYawPitchRoll(&r, 0.1f, 0.2f, 0.3f);
    stack->LoadMatrix(&a);
    stack->RotateYawPitchRoll(0.1f, 0.2f, 0.3f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &a, &r)));
    stack->LoadMatrix(&a);
    stack->RotateYawPitchRollLocal(0.1f, 0.2f, 0.3f);
    EXPECT_TRUE(same(*stack->GetTop(), *D3DXMatrixMultiply(&expected, &r, &a)));

    // A two-level hierarchy as a program draws one: the arm, then the hand relative to it.
    stack->LoadIdentity();
    stack->TranslateLocal(0.0f, 1.0f, 0.0f); // the arm's place
    stack->Push();
    stack->TranslateLocal(2.0f, 0.0f, 0.0f); // the hand, 2 along the arm
    D3DXVECTOR3 origin(0.0f, 0.0f, 0.0f), at;
    D3DXVec3TransformCoord(&at, &origin, stack->GetTop());
    EXPECT_FLOAT_EQ(at.x, 2.0f);
    EXPECT_FLOAT_EQ(at.y, 1.0f);
    stack->Pop();
    D3DXVec3TransformCoord(&at, &origin, stack->GetTop());
    EXPECT_FLOAT_EQ(at.x, 0.0f);

    IUnknown *unknown = nullptr;
    EXPECT_EQ(stack->QueryInterface(IID_IUnknown, reinterpret_cast<void **>(&unknown)), S_OK);
    EXPECT_EQ(unknown, static_cast<IUnknown *>(stack));
    unknown->Release();
    void *other = reinterpret_cast<void *>(1);
    EXPECT_EQ(stack->QueryInterface(IID_ID3DXBuffer, &other), E_NOINTERFACE);
    EXPECT_EQ(other, nullptr);
    EXPECT_EQ(stack->Release(), 0u);
}

TEST(D3DXBuffer, HoldsItsBytesZeroedAndAnswersItsInterface)
{
    ID3DXBuffer *buffer = nullptr;
    ASSERT_EQ(D3DXCreateBuffer(64, &buffer), D3D_OK);
    EXPECT_EQ(buffer->GetBufferSize(), 64u);
    const unsigned char *bytes = static_cast<const unsigned char *>(buffer->GetBufferPointer());
    ASSERT_NE(bytes, nullptr);
    for (int i = 0; i < 64; ++i) EXPECT_EQ(bytes[i], 0);
    ID3DXBuffer *again = nullptr;
    EXPECT_EQ(buffer->QueryInterface(IID_ID3DXBuffer, reinterpret_cast<void **>(&again)), S_OK);
    EXPECT_EQ(again, buffer);
    EXPECT_EQ(again->Release(), 1u);
    EXPECT_EQ(buffer->Release(), 0u);
    EXPECT_EQ(D3DXCreateBuffer(16, nullptr), D3DERR_INVALIDCALL);
}
