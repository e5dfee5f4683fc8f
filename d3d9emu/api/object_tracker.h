// D3D9EMU_DEBUG=1: the device records every object it creates and where the application
// created it, so that when the application lets go of the device while still holding
// some of its objects, each leaked object is named with its creation site.
#pragma once

#include "api/com_object.h"

#include <cstdio>
#include <mutex>
#include <unordered_map>
#include <vector>

namespace d3d9emu::api {

class ObjectTracker {
public:
    void add(TrackedChild *child);
    void remove(TrackedChild *child);
    // Writes one line per object the application still holds; returns how many.
    size_t reportLeaks(std::FILE *out) const;

private:
    struct Record {
        uint64_t serial;
        std::vector<void *> stack; // return addresses at creation, innermost first
    };
    mutable std::mutex mutex_;
    std::unordered_map<TrackedChild *, Record> live_;
    uint64_t created_ = 0;
};

} // namespace d3d9emu::api
