// The image module's interface. OpenImageIO links some 250 libraries (video, GIS, DICOM,
// OpenVDB ...), about 90 MB resident once loaded: the module libd3d9emu-images.so holds
// it and is opened the first time a program reads or writes an image file
// (image_file.cpp), so that a program that never does pays nothing for it. C names, for
// dlsym; each fills `error` with the reason when it returns false.
#pragma once

#include "present/image_file.h"

extern "C" {
__attribute__((visibility("default"))) bool d3d9emu_write_image(const std::string &path, const uint8_t *pixels,
                                                                uint32_t width, uint32_t height, int pitch,
                                                                D3DFORMAT format, const char *fileType,
                                                                std::string &error);
__attribute__((visibility("default"))) bool d3d9emu_read_image_file(const std::string &path,
                                                                    d3d9emu::DecodedImage &out, std::string &error);
__attribute__((visibility("default"))) bool d3d9emu_read_image_memory(const void *data, size_t size,
                                                                      d3d9emu::DecodedImage &out, std::string &error);
}
