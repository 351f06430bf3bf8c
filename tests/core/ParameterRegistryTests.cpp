// SPDX-License-Identifier: MIT
#include "penumbra/core/ParameterRegistry.h"

#include <gtest/gtest.h>

#include <string>

namespace penumbra {
namespace {

struct Settings {
    float elevation = 45.0f;
    float bias = 0.5f;
    int resolution = 2048;
    int cascades = 4;
    bool enabled = true;
    int tonemap = 0;
    glm::vec3 color{1.0f, 1.0f, 1.0f};
};

class ParameterRegistryTest : public ::testing::Test {
protected:
    void SetUp() override {
        registry.addFloat("sun.elevation", &settings.elevation, -90.0f, 90.0f, "sun height in degrees");
        registry.addFloat("shadow.bias", &settings.bias, 0.1f, 2.0f);
        registry.addInt("shadow.resolution", &settings.resolution, 256, 8192, "shadow map size");
        registry.addInt("shadow.cascades", &settings.cascades, 1, 4);
        registry.addBool("shadow.enabled", &settings.enabled);
        registry.addEnum("tonemap.operator", &settings.tonemap, {"aces", "reinhard", "none"});
        registry.addColor("sun.color", &settings.color);
    }

    std::string errorOf(std::string_view key, std::string_view text) {
        Status status = registry.set(key, text);
        EXPECT_FALSE(status.ok()) << key << "=" << text << " unexpectedly succeeded";
        return status.ok() ? std::string() : status.error().message;
    }

    Settings settings;
    ParameterRegistry registry;
};

TEST_F(ParameterRegistryTest, ParamsKeepRegistrationOrderAndMetadata) {
    const std::vector<Param>& params = registry.params();
    ASSERT_EQ(params.size(), 7u);
    EXPECT_EQ(params[0].key, "sun.elevation");
    EXPECT_EQ(params[6].key, "sun.color");
    const Param* resolution = registry.find("shadow.resolution");
    ASSERT_NE(resolution, nullptr);
    EXPECT_EQ(resolution->type, ParamType::Int);
    EXPECT_EQ(resolution->target, &settings.resolution);
    EXPECT_EQ(resolution->minValue, 256.0f);
    EXPECT_EQ(resolution->maxValue, 8192.0f);
    EXPECT_EQ(resolution->description, "shadow map size");
    const Param* tonemap = registry.find("tonemap.operator");
    ASSERT_NE(tonemap, nullptr);
    EXPECT_EQ(tonemap->type, ParamType::Enum);
    EXPECT_EQ(tonemap->enumNames.size(), 3u);
    EXPECT_EQ(tonemap->maxValue, 2.0f);
    EXPECT_EQ(registry.find("shadow"), nullptr);
    EXPECT_EQ(registry.find("SUN.ELEVATION"), nullptr);
}

TEST_F(ParameterRegistryTest, SetsFloat) {
    EXPECT_TRUE(registry.set("sun.elevation", "30.5").ok());
    EXPECT_FLOAT_EQ(settings.elevation, 30.5f);
    EXPECT_TRUE(registry.set("sun.elevation", " -90 ").ok());
    EXPECT_FLOAT_EQ(settings.elevation, -90.0f);
    EXPECT_TRUE(registry.set("sun.elevation", "+1e1").ok());
    EXPECT_FLOAT_EQ(settings.elevation, 10.0f);
    EXPECT_TRUE(registry.set("shadow.bias", "0.1").ok()) << "bounds compare as float";
    EXPECT_FLOAT_EQ(settings.bias, 0.1f);
    EXPECT_EQ(registry.get("sun.elevation"), "10");
}

TEST_F(ParameterRegistryTest, RejectsBadFloats) {
    EXPECT_EQ(errorOf("sun.elevation", "abc"), "sun.elevation: 'abc' is not a number");
    EXPECT_EQ(errorOf("sun.elevation", "12deg"), "sun.elevation: '12deg' is not a number");
    EXPECT_EQ(errorOf("sun.elevation", ""), "sun.elevation: '' is not a number");
    EXPECT_EQ(errorOf("sun.elevation", "+-3"), "sun.elevation: '+-3' is not a number");
    EXPECT_EQ(errorOf("sun.elevation", "nan"), "sun.elevation: 'nan' is not a finite number");
    EXPECT_EQ(errorOf("sun.elevation", "inf"), "sun.elevation: 'inf' is not a finite number");
    EXPECT_EQ(errorOf("sun.elevation", "-infinity"), "sun.elevation: '-infinity' is not a finite number");
    EXPECT_EQ(errorOf("sun.elevation", "90.5"), "sun.elevation: value 90.5 is out of range [-90, 90]");
    EXPECT_EQ(errorOf("sun.elevation", "1e300"), "sun.elevation: value 1e300 is out of range [-90, 90]");
    EXPECT_EQ(errorOf("sun.elevation", "1e999"), "sun.elevation: value 1e999 is out of range [-90, 90]");
    EXPECT_EQ(errorOf("shadow.bias", "0.05"), "shadow.bias: value 0.05 is out of range [0.1, 2]");
    EXPECT_FLOAT_EQ(settings.elevation, 45.0f);
}

TEST_F(ParameterRegistryTest, SetsInt) {
    EXPECT_TRUE(registry.set("shadow.resolution", "4096").ok());
    EXPECT_EQ(settings.resolution, 4096);
    EXPECT_TRUE(registry.set("shadow.resolution", "256").ok());
    EXPECT_TRUE(registry.set("shadow.resolution", "8192").ok());
    EXPECT_EQ(registry.get("shadow.resolution"), "8192");
}

TEST_F(ParameterRegistryTest, RejectsBadInts) {
    EXPECT_EQ(errorOf("shadow.resolution", "99999"), "shadow.resolution: value 99999 is out of range [256, 8192]");
    EXPECT_EQ(errorOf("shadow.resolution", "255"), "shadow.resolution: value 255 is out of range [256, 8192]");
    EXPECT_EQ(errorOf("shadow.resolution", "-5"), "shadow.resolution: value -5 is out of range [256, 8192]");
    EXPECT_EQ(errorOf("shadow.resolution", "99999999999999999999"),
              "shadow.resolution: value 99999999999999999999 is out of range [256, 8192]");
    EXPECT_EQ(errorOf("shadow.cascades", "3.5"), "shadow.cascades: '3.5' is not an integer");
    EXPECT_EQ(errorOf("shadow.cascades", "2e0"), "shadow.cascades: '2e0' is not an integer");
    EXPECT_EQ(errorOf("shadow.cascades", "two"), "shadow.cascades: 'two' is not a number");
    EXPECT_EQ(errorOf("shadow.cascades", "0x3"), "shadow.cascades: '0x3' is not a number");
    EXPECT_EQ(settings.resolution, 2048);
    EXPECT_EQ(settings.cascades, 4);
}

TEST_F(ParameterRegistryTest, SetsBoolFromAllSpellings) {
    for (const char* text : {"false", "0", "off", "OFF", "False"}) {
        settings.enabled = true;
        EXPECT_TRUE(registry.set("shadow.enabled", text).ok()) << text;
        EXPECT_FALSE(settings.enabled) << text;
    }
    for (const char* text : {"true", "1", "on", "TRUE", "On"}) {
        settings.enabled = false;
        EXPECT_TRUE(registry.set("shadow.enabled", text).ok()) << text;
        EXPECT_TRUE(settings.enabled) << text;
    }
    EXPECT_EQ(registry.get("shadow.enabled"), "true");
    EXPECT_EQ(errorOf("shadow.enabled", "yes please"),
              "shadow.enabled: 'yes please' is not a boolean (true/false, 1/0, on/off)");
    EXPECT_EQ(errorOf("shadow.enabled", "2"), "shadow.enabled: '2' is not a boolean (true/false, 1/0, on/off)");
}

TEST_F(ParameterRegistryTest, SetsEnumByNameOrIndex) {
    EXPECT_TRUE(registry.set("tonemap.operator", "reinhard").ok());
    EXPECT_EQ(settings.tonemap, 1);
    EXPECT_TRUE(registry.set("tonemap.operator", "NONE").ok());
    EXPECT_EQ(settings.tonemap, 2);
    EXPECT_EQ(registry.get("tonemap.operator"), "none");
    EXPECT_TRUE(registry.set("tonemap.operator", "0").ok());
    EXPECT_EQ(settings.tonemap, 0);
    EXPECT_EQ(registry.get("tonemap.operator"), "aces");
    EXPECT_EQ(errorOf("tonemap.operator", "foo"), "tonemap.operator: 'foo' is not one of aces, reinhard, none");
    EXPECT_EQ(errorOf("tonemap.operator", "3"),
              "tonemap.operator: index 3 is out of range [0, 2] (aces, reinhard, none)");
    EXPECT_EQ(errorOf("tonemap.operator", "-1"),
              "tonemap.operator: index -1 is out of range [0, 2] (aces, reinhard, none)");
    EXPECT_EQ(settings.tonemap, 0);
    settings.tonemap = 7;
    EXPECT_EQ(registry.get("tonemap.operator"), "7");
}

TEST_F(ParameterRegistryTest, SetsColor) {
    EXPECT_TRUE(registry.set("sun.color", "1,0.5,0.25").ok());
    EXPECT_EQ(settings.color, glm::vec3(1.0f, 0.5f, 0.25f));
    EXPECT_TRUE(registry.set("sun.color", " 4 , 2.5 ,0 ").ok()) << "HDR and spaces";
    EXPECT_EQ(settings.color, glm::vec3(4.0f, 2.5f, 0.0f));
    EXPECT_EQ(registry.get("sun.color"), "4,2.5,0");
    const Param* color = registry.find("sun.color");
    ASSERT_NE(color, nullptr);
    EXPECT_EQ(color->minValue, 0.0f);
}

TEST_F(ParameterRegistryTest, RejectsBadColors) {
    const std::string shape = " is not a colour r,g,b (e.g. 1,0.9,0.8)";
    EXPECT_EQ(errorOf("sun.color", "1,2"), "sun.color: '1,2'" + shape);
    EXPECT_EQ(errorOf("sun.color", "1,2,3,4"), "sun.color: '1,2,3,4'" + shape);
    EXPECT_EQ(errorOf("sun.color", "1,,3"), "sun.color: '1,,3'" + shape);
    EXPECT_EQ(errorOf("sun.color", ""), "sun.color: ''" + shape);
    EXPECT_EQ(errorOf("sun.color", "1,x,3"), "sun.color: 'x' in '1,x,3' is not a number");
    EXPECT_EQ(errorOf("sun.color", "1,nan,3"), "sun.color: 'nan' in '1,nan,3' is not a finite number");
    EXPECT_EQ(errorOf("sun.color", "1,1e39,3"), "sun.color: '1e39' in '1,1e39,3' is not a finite number");
    EXPECT_EQ(errorOf("sun.color", "1,-0.5,3"),
              "sun.color: component -0.5 in '1,-0.5,3' is negative (colour components must be >= 0)");
    EXPECT_EQ(settings.color, glm::vec3(1.0f));
}

TEST_F(ParameterRegistryTest, UnknownKeySuggestsNearMatches) {
    EXPECT_EQ(errorOf("shadow.resolutoin", "2048"),
              "unknown parameter 'shadow.resolutoin' (did you mean: shadow.resolution?)");
    EXPECT_EQ(errorOf("completely.unrelated", "1"), "unknown parameter 'completely.unrelated'");
}

TEST_F(ParameterRegistryTest, NearMatchesByEditDistanceClosestFirst) {
    EXPECT_EQ(registry.nearMatches("shadow.resolutoin"), std::vector<std::string>{"shadow.resolution"});
    EXPECT_EQ(registry.nearMatches("Shadow.Resolution"), std::vector<std::string>{"shadow.resolution"});
    EXPECT_EQ(registry.nearMatches("shadow.cascade"), std::vector<std::string>{"shadow.cascades"});
    EXPECT_TRUE(registry.nearMatches("xyz").empty());
    EXPECT_TRUE(registry.nearMatches("").empty());
}

TEST_F(ParameterRegistryTest, NearMatchesByLastSegment) {
    EXPECT_EQ(registry.nearMatches("resolution"), std::vector<std::string>{"shadow.resolution"});
    EXPECT_EQ(registry.nearMatches("shadows.map.resolution"), std::vector<std::string>{"shadow.resolution"});
    EXPECT_EQ(registry.nearMatches("light.elevation"), std::vector<std::string>{"sun.elevation"});
    EXPECT_EQ(registry.nearMatches("resolutoin"), std::vector<std::string>{"shadow.resolution"});
}

TEST_F(ParameterRegistryTest, NearMatchesRanksAndLimits) {
    ParameterRegistry many;
    int a = 0, b = 0, c = 0, d = 0;
    many.addInt("fog.densty", &a, 0, 1);
    many.addInt("fog.density", &b, 0, 1);
    many.addInt("sky.density", &c, 0, 1);
    many.addInt("water.density", &d, 0, 1);
    using Keys = std::vector<std::string>;
    EXPECT_EQ(many.nearMatches("fog.densityy"), (Keys{"fog.density", "fog.densty", "sky.density"}));
    EXPECT_EQ(many.nearMatches("fog.densityy", 1), Keys{"fog.density"});
    // An exact last segment ranks ahead of a near one.
    EXPECT_EQ(many.nearMatches("haze.density", 10), (Keys{"fog.density", "sky.density", "water.density", "fog.densty"}));
}

TEST(EditDistance, IsCaseInsensitiveLevenshtein) {
    EXPECT_EQ(editDistance("", ""), 0u);
    EXPECT_EQ(editDistance("abc", ""), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("Flaw", "lawn"), 2u);
    EXPECT_EQ(editDistance("ABC", "abc"), 0u);
}

TEST_F(ParameterRegistryTest, RevisionBumpsOnSuccessOnly) {
    uint64_t start = registry.revision();
    EXPECT_TRUE(registry.set("shadow.resolution", "1024").ok());
    EXPECT_EQ(registry.revision(), start + 1);
    EXPECT_FALSE(registry.set("shadow.resolution", "1").ok());
    EXPECT_FALSE(registry.set("nope", "1").ok());
    EXPECT_EQ(registry.revision(), start + 1);
    registry.touch();
    EXPECT_EQ(registry.revision(), start + 2);
    registry.clear();
    EXPECT_GT(registry.revision(), start + 2);
}

TEST_F(ParameterRegistryTest, GetUnknownKeyIsEmpty) {
    EXPECT_FALSE(registry.get("nope").has_value());
    EXPECT_EQ(registry.get("shadow.bias"), "0.5");
}

TEST_F(ParameterRegistryTest, ClearRemovesEverythingAndAllowsReRegistration) {
    registry.clear();
    EXPECT_TRUE(registry.params().empty());
    EXPECT_EQ(registry.find("sun.elevation"), nullptr);
    Status status = registry.set("sun.elevation", "1");
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error().message, "unknown parameter 'sun.elevation'");
    float other = 0.0f;
    registry.addFloat("sun.elevation", &other, 0.0f, 1.0f);
    EXPECT_TRUE(registry.set("sun.elevation", "1").ok());
    EXPECT_EQ(other, 1.0f);
    EXPECT_FLOAT_EQ(settings.elevation, 45.0f);
}

#if !defined(NDEBUG) && GTEST_HAS_DEATH_TEST
TEST(ParameterRegistryDeathTest, DuplicateKeyAsserts) {
    ParameterRegistry registry;
    int a = 0, b = 0;
    registry.addInt("x.y", &a, 0, 1);
    EXPECT_DEATH(registry.addInt("x.y", &b, 0, 1), "duplicate");
}
#endif

} // namespace
} // namespace penumbra
