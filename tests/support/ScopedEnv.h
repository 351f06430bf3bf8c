// SPDX-License-Identifier: MIT
#pragma once
#include <cstdlib>
#include <optional>
#include <string>

namespace penumbra {

// Sets an environment variable for one scope and restores the previous value (or its absence).
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : mName(name) {
        if (const char* old = std::getenv(name)) mOld = old;
        setenv(name, value, 1);
    }
    ~ScopedEnv() {
        if (mOld) setenv(mName, mOld->c_str(), 1);
        else unsetenv(mName);
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    const char* mName;
    std::optional<std::string> mOld;
};

} // namespace penumbra
