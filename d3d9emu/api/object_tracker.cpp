#include "api/object_tracker.h"

#include <dlfcn.h>
#include <execinfo.h>

#include <algorithm>

namespace d3d9emu::api {

namespace {

// The first return address outside this library after the frames inside it (a
// sanitizer's backtrace interceptor may come before them): the application's call that
// created the object. Printed as module+offset, which `addr2line -e module offset` resolves.
void printCreationSite(std::FILE *out, const std::vector<void *> &stack)
{
    Dl_info self{};
    dladdr(reinterpret_cast<void *>(&printCreationSite), &self);
    bool inside = false;
    for (void *address : stack) {
        Dl_info info{};
        if (!dladdr(address, &info)) continue;
        if (info.dli_fbase == self.dli_fbase) inside = true;
        if (!inside || info.dli_fbase == self.dli_fbase) continue;
        const uintptr_t offset = uintptr_t(address) - uintptr_t(info.dli_fbase) - 1; // the call, not the return
        std::fprintf(out, "created at %s+0x%zx", info.dli_fname ? info.dli_fname : "?", size_t(offset));
        if (info.dli_sname) std::fprintf(out, " (%s)", info.dli_sname);
        return;
    }
    std::fprintf(out, "created inside d3d9emu");
}

} // namespace

void ObjectTracker::add(TrackedChild *child)
{
    Record record;
    void *frames[24];
    const int n = backtrace(frames, 24);
    record.stack.assign(frames, frames + std::max(n, 0));
    std::lock_guard<std::mutex> lock(mutex_);
    record.serial = ++created_;
    live_[child] = std::move(record);
}

void ObjectTracker::remove(TrackedChild *child)
{
    std::lock_guard<std::mutex> lock(mutex_);
    live_.erase(child);
}

size_t ObjectTracker::reportLeaks(std::FILE *out) const
{
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<uint64_t, TrackedChild *>> leaked;
    for (const auto &[child, record] : live_)
        if (child->publicRefs() > 0) leaked.emplace_back(record.serial, child);
    std::sort(leaked.begin(), leaked.end());
    if (leaked.empty()) return 0;
    std::fprintf(out, "d3d9emu: the device was released with %zu object(s) still referenced:\n", leaked.size());
    for (const auto &[serial, child] : leaked) {
        std::fprintf(out, "d3d9emu:   %s #%llu refs=%lu ", child->kind(), (unsigned long long)serial,
                     (unsigned long)child->publicRefs());
        printCreationSite(out, live_.at(child).stack);
        std::fprintf(out, "\n");
    }
    return leaked.size();
}

} // namespace d3d9emu::api
