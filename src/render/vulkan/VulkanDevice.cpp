// SPDX-License-Identifier: MIT
#include "render/vulkan/VulkanDevice.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace penumbra {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

const char* typeName(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
    default: return "other";
    }
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
    }
}

PhysicalDeviceInfo describe(VkPhysicalDevice pd) {
    VkPhysicalDeviceDriverProperties driver{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &driver};
    vkGetPhysicalDeviceProperties2(pd, &props);
    PhysicalDeviceInfo info;
    info.name = props.properties.deviceName;
    info.type = typeName(props.properties.deviceType);
    info.apiVersion = props.properties.apiVersion;
    info.driver = std::string(driver.driverName) + " " + driver.driverInfo;
    return info;
}

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const auto& l) { return std::strcmp(l.layerName, name) == 0; });
}

bool hasInstanceExtension(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, exts.data());
    return std::any_of(exts.begin(), exts.end(), [&](const auto& e) { return std::strcmp(e.extensionName, name) == 0; });
}

bool deviceSuitable(VkPhysicalDevice pd, bool needSwapchain) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    if (p.apiVersion < VK_API_VERSION_1_3) return false;
    // The light-culling passes reduce tile depth bounds with subgroup arithmetic in compute.
    VkPhysicalDeviceSubgroupProperties subgroups{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 p2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &subgroups};
    vkGetPhysicalDeviceProperties2(pd, &p2);
    constexpr VkSubgroupFeatureFlags kSubgroupOps = VK_SUBGROUP_FEATURE_BASIC_BIT | VK_SUBGROUP_FEATURE_ARITHMETIC_BIT;
    if (!(subgroups.supportedStages & VK_SHADER_STAGE_COMPUTE_BIT) ||
        (subgroups.supportedOperations & kSubgroupOps) != kSubgroupOps)
        return false;
    VkPhysicalDeviceVulkan13Features f13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 f2{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &f13};
    vkGetPhysicalDeviceFeatures2(pd, &f2);
    // maintenance4: glslang's SPIR-V 1.6 compute shaders declare their group size with LocalSizeId.
    if (!f13.dynamicRendering || !f13.synchronization2 || !f13.maintenance4) return false;
    if (!needSwapchain) return true;
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateDeviceExtensionProperties(pd, nullptr, &count, exts.data());
    return std::any_of(exts.begin(), exts.end(),
                       [](const auto& e) { return std::strcmp(e.extensionName, VK_KHR_SWAPCHAIN_EXTENSION_NAME) == 0; });
}

Result<VkInstance> createBareInstance(const std::vector<const char*>& layers, const std::vector<const char*>& exts,
                                      const void* next) {
    VkApplicationInfo app{.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO,
                          .pApplicationName = "penumbra",
                          .applicationVersion = 1,
                          .pEngineName = "penumbra",
                          .engineVersion = 1,
                          .apiVersion = VK_API_VERSION_1_3};
    VkInstanceCreateInfo ci{.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO,
                            .pNext = next,
                            .pApplicationInfo = &app,
                            .enabledLayerCount = static_cast<uint32_t>(layers.size()),
                            .ppEnabledLayerNames = layers.data(),
                            .enabledExtensionCount = static_cast<uint32_t>(exts.size()),
                            .ppEnabledExtensionNames = exts.data()};
    VkInstance instance = VK_NULL_HANDLE;
    VkResult r = vkCreateInstance(&ci, nullptr, &instance);
    if (r == VK_ERROR_INCOMPATIBLE_DRIVER || r == VK_ERROR_INITIALIZATION_FAILED)
        return Error{"no Vulkan 1.3 driver found (vkCreateInstance: " + std::string(vkResultName(r)) +
                     "); install mesa-vulkan-drivers for lavapipe"};
    if (r != VK_SUCCESS) return Error{std::string("vkCreateInstance failed: ") + vkResultName(r)};
    return instance;
}

} // namespace

VKAPI_ATTR VkBool32 VKAPI_CALL VulkanDevice::debugCallback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                           VkDebugUtilsMessageTypeFlagsEXT types,
                                                           const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                           void* user) {
    auto* self = static_cast<VulkanDevice*>(user);
    const bool isValidation = (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT) != 0;
    LogLevel level = LogLevel::Debug;
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) level = LogLevel::Error;
    else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) level = LogLevel::Warning;
    if (isValidation && level >= LogLevel::Warning) self->mValidationMessages++;
    self->mLog.write(level, isValidation ? "validation" : "vulkan", data->pMessage ? data->pMessage : "");
    return VK_FALSE;
}

Result<std::unique_ptr<VulkanDevice>> VulkanDevice::create(const DeviceConfig& config, Log& log) {
    std::unique_ptr<VulkanDevice> device(new VulkanDevice(log));
    Status s = device->init(config);
    if (!s) return s.error();
    return device;
}

Status VulkanDevice::init(const DeviceConfig& config) {
    if (Status s = createInstance(config); !s) return s;
    if (config.createSurface) {
        mSurface = config.createSurface(mInstance);
        if (mSurface == VK_NULL_HANDLE) return Error{"could not create a window surface"};
    }
    if (Status s = pickPhysicalDevice(config); !s) return s;
    createLogicalDevice();
    return {};
}

Status VulkanDevice::createInstance(const DeviceConfig& config) {
    std::vector<const char*> layers;
    std::vector<const char*> exts;
    for (const auto& e : config.instanceExtensions) exts.push_back(e.c_str());
    if (config.validation) {
        if (!hasLayer(kValidationLayer))
            return Error{"--validation: the layer VK_LAYER_KHRONOS_validation is not installed "
                         "(Debian package vulkan-validationlayers)"};
        layers.push_back(kValidationLayer);
    }
    mDebugUtils = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (mDebugUtils) exts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

    VkDebugUtilsMessengerCreateInfoEXT messenger{
        .sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT,
        .messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT,
        .messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT,
        .pfnUserCallback = &VulkanDevice::debugCallback,
        .pUserData = this};
    auto instance = createBareInstance(layers, exts, mDebugUtils ? &messenger : nullptr);
    if (!instance) return instance.error();
    mInstance = *instance;
    if (mDebugUtils) {
        auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(mInstance, "vkCreateDebugUtilsMessengerEXT"));
        VK_CHECK(createMessenger(mInstance, &messenger, nullptr, &mMessenger));
        mSetObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(mInstance, "vkSetDebugUtilsObjectNameEXT"));
    }
    return {};
}

Status VulkanDevice::pickPhysicalDevice(const DeviceConfig& config) {
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(mInstance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(mInstance, &count, devices.data());
    if (devices.empty()) return Error{"no Vulkan device found; install mesa-vulkan-drivers for lavapipe"};

    const bool needSwapchain = mSurface != VK_NULL_HANDLE;
    std::vector<VkPhysicalDevice> candidates;
    std::string names;
    for (VkPhysicalDevice pd : devices) {
        PhysicalDeviceInfo info = describe(pd);
        names += (names.empty() ? "" : ", ") + info.name;
        if (!config.deviceSubstring.empty() && lower(info.name).find(lower(config.deviceSubstring)) == std::string::npos)
            continue;
        if (deviceSuitable(pd, needSwapchain)) candidates.push_back(pd);
    }
    if (candidates.empty()) {
        if (!config.deviceSubstring.empty())
            return Error{"--device: no Vulkan 1.3 device matches '" + config.deviceSubstring + "' (devices: " + names + ")"};
        return Error{"no device supports Vulkan 1.3 with dynamic rendering, synchronization2, maintenance4 and "
                     "subgroup arithmetic in compute shaders (devices: " + names + ")"};
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](VkPhysicalDevice a, VkPhysicalDevice b) {
        VkPhysicalDeviceProperties pa, pb;
        vkGetPhysicalDeviceProperties(a, &pa);
        vkGetPhysicalDeviceProperties(b, &pb);
        return typeRank(pa.deviceType) < typeRank(pb.deviceType);
    });

    for (VkPhysicalDevice pd : candidates) {
        uint32_t qCount = 0;
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &qCount, nullptr);
        std::vector<VkQueueFamilyProperties> families(qCount);
        vkGetPhysicalDeviceQueueFamilyProperties(pd, &qCount, families.data());
        for (uint32_t i = 0; i < qCount; ++i) {
            const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
            if ((families[i].queueFlags & need) != need) continue;
            if (needSwapchain) {
                VkBool32 present = VK_FALSE;
                vkGetPhysicalDeviceSurfaceSupportKHR(pd, i, mSurface, &present);
                if (!present) continue;
            }
            mPhysical = pd;
            mQueueFamily = i;
            mTimestamps = families[i].timestampValidBits > 0;
            vkGetPhysicalDeviceProperties(pd, &mProperties);
            mInfo = describe(pd);
            mTimestamps = mTimestamps && mProperties.limits.timestampPeriod > 0.0f;
            mLog.info("vulkan", "device: " + mInfo.name + " (" + mInfo.type + ", " + mInfo.driver + ")");
            return {};
        }
    }
    return Error{"no device has a graphics+compute queue that can present to the window"};
}

void VulkanDevice::createLogicalDevice() {
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO,
                                  .queueFamilyIndex = mQueueFamily,
                                  .queueCount = 1,
                                  .pQueuePriorities = &priority};
    VkPhysicalDeviceFeatures supported{};
    vkGetPhysicalDeviceFeatures(mPhysical, &supported);
    VkPhysicalDeviceVulkan13Features f13{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES,
                                         .synchronization2 = VK_TRUE,
                                         .dynamicRendering = VK_TRUE,
                                         .maintenance4 = VK_TRUE};
    VkPhysicalDeviceVulkan12Features f12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, .pNext = &f13};
    VkPhysicalDeviceFeatures2 features{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, .pNext = &f12};
    features.features.samplerAnisotropy = supported.samplerAnisotropy;
    features.features.fillModeNonSolid = supported.fillModeNonSolid;
    features.features.depthClamp = supported.depthClamp;
    features.features.vertexPipelineStoresAndAtomics = supported.vertexPipelineStoresAndAtomics;
    features.features.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
    features.features.pipelineStatisticsQuery = supported.pipelineStatisticsQuery;
    mPipelineStatistics = supported.pipelineStatisticsQuery == VK_TRUE;
    std::vector<const char*> exts;
    if (mSurface) exts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    VkDeviceCreateInfo ci{.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO,
                          .pNext = &features,
                          .queueCreateInfoCount = 1,
                          .pQueueCreateInfos = &queue,
                          .enabledExtensionCount = static_cast<uint32_t>(exts.size()),
                          .ppEnabledExtensionNames = exts.data()};
    VK_CHECK(vkCreateDevice(mPhysical, &ci, nullptr, &mDevice));
    vkGetDeviceQueue(mDevice, mQueueFamily, 0, &mQueue);
    setName(mDevice, VK_OBJECT_TYPE_DEVICE, "penumbra.device");
    setName(mQueue, VK_OBJECT_TYPE_QUEUE, "penumbra.queue");
}

bool VulkanDevice::formatSupports(VkFormat format, VkFormatFeatureFlags features) const {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(mPhysical, format, &props);
    return (props.optimalTilingFeatures & features) == features;
}

void VulkanDevice::setName(VkObjectType type, uint64_t handle, const std::string& name) const {
    if (!mSetObjectName || !mDevice) return;
    VkDebugUtilsObjectNameInfoEXT info{.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT,
                                       .objectType = type,
                                       .objectHandle = handle,
                                       .pObjectName = name.c_str()};
    mSetObjectName(mDevice, &info);
}

Result<std::vector<PhysicalDeviceInfo>> VulkanDevice::listDevices(Log&) {
    auto instance = createBareInstance({}, {}, nullptr);
    if (!instance) return instance.error();
    uint32_t count = 0;
    vkEnumeratePhysicalDevices(*instance, &count, nullptr);
    std::vector<VkPhysicalDevice> devices(count);
    vkEnumeratePhysicalDevices(*instance, &count, devices.data());
    std::vector<PhysicalDeviceInfo> out;
    for (VkPhysicalDevice pd : devices) out.push_back(describe(pd));
    vkDestroyInstance(*instance, nullptr);
    return out;
}

VulkanDevice::~VulkanDevice() {
    if (mDevice) vkDestroyDevice(mDevice, nullptr);
    if (mSurface) vkDestroySurfaceKHR(mInstance, mSurface, nullptr);
    if (mMessenger) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(mInstance, "vkDestroyDebugUtilsMessengerEXT"));
        destroy(mInstance, mMessenger, nullptr);
    }
    if (mInstance) vkDestroyInstance(mInstance, nullptr);
}

} // namespace penumbra
