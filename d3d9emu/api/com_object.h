// Reference counting as D3D9 does it.
//
// DeviceChild is the base of every object a device creates. It holds a reference to its
// device while the application holds one to it (creating a resource adds one to the
// device's count, as on Windows). Besides the public count it has a private bind count:
// SetStreamSource, SetIndices, SetRenderTarget... keep an object alive without changing
// the count the application sees, as D3D9 does. The object is deleted when both are zero.
//
// Objects the device owns (the implicit back buffer and depth-stencil) start at a public
// count of zero and are never deleted by Release; they add one to the device while the
// application holds them.
#pragma once

#include <d3d9.h>

#include <atomic>
#include <mutex>

namespace d3d9emu::api {

class Device9;

// What the device's leak report (D3D9EMU_DEBUG=1) asks of each object it created.
class TrackedChild {
public:
    virtual ULONG publicRefs() const = 0;
    virtual const char *kind() const = 0; // the interface name

protected:
    ~TrackedChild() = default;
};

// Defined in device9.cpp: a reference a child holds on its device; the record of live
// children; and the device's lock, which is only taken for D3DCREATE_MULTITHREADED.
void retainDevice(Device9 *device);
void releaseDevice(Device9 *device);
void trackChild(Device9 *device, TrackedChild *child);
void untrackChild(Device9 *device, TrackedChild *child);
std::unique_lock<std::recursive_mutex> lockDevice(Device9 *device);

template <class Interface>
class DeviceChild : public Interface, public TrackedChild {
public:
    DeviceChild(Device9 *device, bool ownedByDevice, const char *kind)
        : device_(device), ownedByDevice_(ownedByDevice), kind_(kind)
    {
        trackChild(device_, this);
        if (!ownedByDevice_) {
            refs_ = 1;
            retainDevice(device_);
        }
    }
    virtual ~DeviceChild() { untrackChild(device_, this); }

    ULONG STDMETHODCALLTYPE AddRef() override
    {
        const ULONG r = ++refs_;
        if (r == 1) retainDevice(device_);
        return r;
    }

    ULONG STDMETHODCALLTYPE Release() override
    {
        if (refs_ == 0) return 0; // an over-release is ignored rather than wrapping around
        const ULONG r = --refs_;
        if (r == 0) {
            Device9 *device = device_;
            const bool destroy = !ownedByDevice_ && binds_ == 0;
            if (destroy) delete this;
            releaseDevice(device);
        }
        return r;
    }

    // The device's private references.
    void bind() { ++binds_; }
    void unbind()
    {
        if (--binds_ == 0 && refs_ == 0 && !ownedByDevice_) delete this;
    }

    ULONG publicRefs() const override { return refs_; }
    const char *kind() const override { return kind_; }
    Device9 *device() const { return device_; }

protected:
    Device9 *device_;

private:
    std::atomic<ULONG> refs_{0};
    std::atomic<ULONG> binds_{0};
    const bool ownedByDevice_;
    const char *kind_;
};

// Swaps a bound object for another, keeping the private counts right.
template <class T>
void rebind(T *&slot, T *object)
{
    if (slot == object) return;
    if (object) object->bind();
    T *old = slot;
    slot = object;
    if (old) old->unbind();
}

} // namespace d3d9emu::api
