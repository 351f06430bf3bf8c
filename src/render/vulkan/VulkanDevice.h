// SPDX-License-Identifier: MIT
#pragma once
#include "penumbra/core/Log.h"
#include "penumbra/core/Result.h"
#include "render/vulkan/VkCheck.h"

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace penumbra {

struct DeviceConfig {
    bool validation = false;
    std::string deviceSubstring;                  // pick the first device whose name contains it
    std::vector<std::string> instanceExtensions;  // e.g. what GLFW needs for a surface
    // Creates the presentation surface once the instance exists; empty for headless.
    std::function<VkSurfaceKHR(VkInstance)> createSurface;
};

struct PhysicalDeviceInfo {
    std::string name;
    std::string type; // discrete, integrated, virtual, cpu, other
    uint32_t apiVersion = 0;
    std::string driver;
};

// Instance, debug messenger, physical device, logical device and the one graphics+compute queue.
// Validation messages are logged and counted; the application turns a non-zero count into exit 3.
class VulkanDevice {
public:
    static Result<std::unique_ptr<VulkanDevice>> create(const DeviceConfig& config, Log& log);
    static Result<std::vector<PhysicalDeviceInfo>> listDevices(Log& log);
    ~VulkanDevice();
    VulkanDevice(const VulkanDevice&) = delete;
    VulkanDevice& operator=(const VulkanDevice&) = delete;

    VkInstance instance() const { return mInstance; }
    VkPhysicalDevice physical() const { return mPhysical; }
    VkDevice device() const { return mDevice; }
    VkQueue queue() const { return mQueue; }
    uint32_t queueFamily() const { return mQueueFamily; }
    VkSurfaceKHR surface() const { return mSurface; }
    const VkPhysicalDeviceProperties& properties() const { return mProperties; }
    const PhysicalDeviceInfo& info() const { return mInfo; }
    float timestampPeriodNs() const { return mProperties.limits.timestampPeriod; }
    bool timestampsSupported() const { return mTimestamps; }
    bool pipelineStatisticsSupported() const { return mPipelineStatistics; }
    bool formatSupports(VkFormat format, VkFormatFeatureFlags features) const;

    uint64_t validationMessageCount() const { return mValidationMessages.load(); }
    Log& log() const { return mLog; }

    // Names the object for validation messages and debuggers (no-op without debug utils).
    void setName(VkObjectType type, uint64_t handle, const std::string& name) const;
    template <class T>
    void setName(T handle, VkObjectType type, const std::string& name) const {
        setName(type, reinterpret_cast<uint64_t>(handle), name);
    }

private:
    explicit VulkanDevice(Log& log) : mLog(log) {}
    Status init(const DeviceConfig& config);
    Status createInstance(const DeviceConfig& config);
    Status pickPhysicalDevice(const DeviceConfig& config);
    void createLogicalDevice();
    static VKAPI_ATTR VkBool32 VKAPI_CALL debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                        VkDebugUtilsMessageTypeFlagsEXT types,
                                                        const VkDebugUtilsMessengerCallbackDataEXT* data, void* user);

    Log& mLog;
    VkInstance mInstance = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT mMessenger = VK_NULL_HANDLE;
    VkSurfaceKHR mSurface = VK_NULL_HANDLE;
    VkPhysicalDevice mPhysical = VK_NULL_HANDLE;
    VkDevice mDevice = VK_NULL_HANDLE;
    VkQueue mQueue = VK_NULL_HANDLE;
    uint32_t mQueueFamily = 0;
    VkPhysicalDeviceProperties mProperties{};
    PhysicalDeviceInfo mInfo;
    bool mDebugUtils = false;
    bool mTimestamps = false;
    bool mPipelineStatistics = false;
    std::atomic<uint64_t> mValidationMessages{0};
    PFN_vkSetDebugUtilsObjectNameEXT mSetObjectName = nullptr;
};

} // namespace penumbra
