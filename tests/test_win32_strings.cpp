// The string functions Windows programs call, as their pages document them: <strsafe.h>
// (truncation and HRESULTs), MSVC's secure CRT and its formats, lstr*, and D3D9EMU_INPUT's
// grammar. Inline header code and the Win32 layer's parser: no window needed.
#include <strsafe.h>
#include <tchar.h>
#include <windows.h>

#include "win32/scripted_input.h"

#include <gtest/gtest.h>

#include <string>

TEST(Strsafe, CopyCutsToTheBufferTerminatesAndSaysSo)
{
    char small[6];
    EXPECT_EQ(StringCchCopyA(small, 6, "hello"), S_OK);
    EXPECT_STREQ(small, "hello");
    EXPECT_EQ(StringCchCopyA(small, 6, "hello, world"), STRSAFE_E_INSUFFICIENT_BUFFER);
    EXPECT_STREQ(small, "hello"); // cut to 5 characters and the terminator
    EXPECT_EQ(StringCchCopyA(small, 0, "x"), STRSAFE_E_INVALID_PARAMETER);
    EXPECT_EQ(StringCchCopyA(small, size_t(STRSAFE_MAX_CCH) + 1, "x"), STRSAFE_E_INVALID_PARAMETER);
    EXPECT_EQ(StringCbCopyA(small, sizeof(small), "abc"), S_OK);
    EXPECT_EQ(StringCchCopyNA(small, 6, "abcdef", 2), S_OK);
    EXPECT_STREQ(small, "ab");

    wchar_t wide[4];
    EXPECT_EQ(StringCbCopyW(wide, sizeof(wide), L"abcdef"), STRSAFE_E_INSUFFICIENT_BUFFER);
    EXPECT_EQ(std::wstring(wide), L"abc");
}

TEST(Strsafe, CatAppendsWithinTheBufferAndRefusesAnUnterminatedOne)
{
    char buf[8] = "abc";
    EXPECT_EQ(StringCchCatA(buf, 8, "de"), S_OK);
    EXPECT_STREQ(buf, "abcde");
    EXPECT_EQ(StringCchCatA(buf, 8, "fghij"), STRSAFE_E_INSUFFICIENT_BUFFER);
    EXPECT_STREQ(buf, "abcdefg");
    char full[3] = {'x', 'y', 'z'};
    EXPECT_EQ(StringCchCatA(full, 3, "a"), STRSAFE_E_INVALID_PARAMETER);
    wchar_t w[8] = L"ab";
    EXPECT_EQ(StringCchCatW(w, 8, L"cd"), S_OK);
    EXPECT_EQ(std::wstring(w), L"abcd");
}

TEST(Strsafe, PrintfTakesMsvcFormatsAndCutsTheResult)
{
    char buf[32];
    EXPECT_EQ(StringCchPrintfA(buf, 32, "FPS: %.1f (%d)", 59.94, 3), S_OK);
    EXPECT_STREQ(buf, "FPS: 59.9 (3)");
    EXPECT_EQ(StringCchPrintfA(buf, 8, "%s", "a long text"), STRSAFE_E_INSUFFICIENT_BUFFER);
    EXPECT_STREQ(buf, "a long ");
    EXPECT_EQ(StringCchPrintfA(buf, 32, "%I64d %S", (long long)1 << 40, L"wide"), S_OK);
    EXPECT_STREQ(buf, "1099511627776 wide");

    // In the wide functions %s is a wide string and %S or %hs a narrow one, as in MSVC.
    wchar_t w[32];
    EXPECT_EQ(StringCchPrintfW(w, 32, L"%s|%S|%hs|%c|%d", L"w\u00e9", "n", "h", L'c', 7), S_OK);
    EXPECT_EQ(std::wstring(w), L"w\u00e9|n|h|c|7");
    EXPECT_EQ(StringCbPrintfW(w, 6 * sizeof(wchar_t), L"%s", L"truncated"), STRSAFE_E_INSUFFICIENT_BUFFER);
    EXPECT_EQ(std::wstring(w), L"trunc");
    size_t n = 0;
    EXPECT_EQ(StringCchLengthW(w, 32, &n), S_OK);
    EXPECT_EQ(n, 5u);
    EXPECT_EQ(StringCchLengthW(w, 3, &n), STRSAFE_E_INVALID_PARAMETER); // longer than the maximum
    EXPECT_EQ(n, 0u);
    EXPECT_EQ(StringCbLengthW(w, sizeof(w), &n), S_OK);
    EXPECT_EQ(n, 5 * sizeof(wchar_t));
}

TEST(MsvcCrt, SecureFunctionsAndTheirArrayForms)
{
    char buf[8];
    EXPECT_EQ(strcpy_s(buf, "abc"), 0); // the array form: the size comes from the type
    EXPECT_STREQ(buf, "abc");
    EXPECT_EQ(strcat_s(buf, "de"), 0);
    EXPECT_STREQ(buf, "abcde");
    testing::internal::CaptureStderr();
    EXPECT_EQ(strcpy_s(buf, "far too long"), ERANGE);
    EXPECT_STREQ(buf, ""); // emptied, as MSVC leaves it
    EXPECT_EQ(strcpy_s(buf, 8, nullptr), EINVAL);
    EXPECT_EQ(sprintf_s(buf, "%d", 123456789), -1);
    EXPECT_NE(testing::internal::GetCapturedStderr().find("strcpy_s"), std::string::npos);
    EXPECT_EQ(strncpy_s(buf, "abcdefghij", _TRUNCATE), STRUNCATE);
    EXPECT_STREQ(buf, "abcdefg");
    EXPECT_EQ(sprintf_s(buf, "%d-%d", 4, 2), 3);
    EXPECT_STREQ(buf, "4-2");

    wchar_t w[8];
    EXPECT_EQ(wcscpy_s(w, L"ab"), 0);
    EXPECT_EQ(swprintf_s(w, L"%s%d", L"x", 5), 2);
    EXPECT_EQ(std::wstring(w), L"x5");
    EXPECT_EQ(_countof(w), 8u);

    // _snprintf: no terminator when the text fills the count, -1 when it is longer.
    char raw[4] = {'#', '#', '#', '#'};
    EXPECT_EQ(_snprintf(raw, 3, "%s", "abc"), 3);
    EXPECT_EQ(raw[3], '#');
    EXPECT_EQ(_snprintf(raw, 3, "%s", "abcd"), -1);
    EXPECT_EQ(_snprintf(raw, 4, "%s", "ab"), 2);
    EXPECT_STREQ(raw, "ab");

    EXPECT_EQ(lstrlenA("four"), 4);
    EXPECT_EQ(lstrlenW(nullptr), 0);
    EXPECT_EQ(lstrcmpiA("Arial", "ARIAL"), 0);
    EXPECT_EQ(_stricmp("a", "B") < 0, true);
    char n[4];
    lstrcpynA(n, "abcdef", 4);
    EXPECT_STREQ(n, "abc");
    FILE *f = nullptr;
    EXPECT_NE(fopen_s(&f, "/nonexistent/file", "rb"), 0);
    EXPECT_EQ(f, nullptr);
    EXPECT_EQ(_tcslen(_T("abc")), 3u);
}

TEST(ScriptedInput, EntriesBecomeInputsInFrameOrderAndMalformedOnesAreLeftOut)
{
    using d3d9emu::win32::ScriptedInput;
    testing::internal::CaptureStderr();
    const std::vector<ScriptedInput> in = d3d9emu::win32::parseScriptedInput(
        "30:key:VK_F2;10:click:100,120;x:key:A;5:key:VK_NOSUCH;12:move:1;20:rdown:3,4;21:wheel:-240;7:up:0x41");
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_NE(said.find("x:key:A"), std::string::npos);
    EXPECT_NE(said.find("VK_NOSUCH"), std::string::npos);
    EXPECT_NE(said.find("12:move:1"), std::string::npos);
    ASSERT_EQ(in.size(), 7u);
    EXPECT_EQ(in[0].frame, 7u);
    EXPECT_EQ(in[0].kind, ScriptedInput::KeyUp);
    EXPECT_EQ(in[0].vk, 'A');
    EXPECT_EQ(in[1].frame, 10u);
    EXPECT_EQ(in[1].kind, ScriptedInput::ButtonDown);
    EXPECT_EQ(in[1].vk, VK_LBUTTON);
    EXPECT_EQ(in[1].x, 100);
    EXPECT_EQ(in[1].y, 120);
    EXPECT_EQ(in[2].frame, 11u); // a click's release comes a frame later
    EXPECT_EQ(in[2].kind, ScriptedInput::ButtonUp);
    EXPECT_EQ(in[3].vk, VK_RBUTTON);
    EXPECT_EQ(in[4].kind, ScriptedInput::Wheel);
    EXPECT_EQ(in[4].delta, -240);
    EXPECT_EQ(in[5].frame, 30u);
    EXPECT_EQ(in[5].vk, VK_F2);
    EXPECT_EQ(in[6].frame, 31u);
    EXPECT_EQ(in[6].kind, ScriptedInput::KeyUp);
}
