// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <utility>
#include <variant>

namespace penumbra {

// A user-caused failure: what went wrong, where (file, key, line) and why.
struct Error {
    std::string message;
};

// Value or Error; the engine's return type for anything a user's input can make fail.
template <class T>
class Result {
public:
    Result(T value) : mData(std::move(value)) {}
    Result(Error error) : mData(std::move(error)) {}

    bool ok() const { return mData.index() == 0; }
    explicit operator bool() const { return ok(); }
    T& value() { return std::get<0>(mData); }
    const T& value() const { return std::get<0>(mData); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() { return value(); }
    const Error& error() const { return std::get<1>(mData); }

private:
    std::variant<T, Error> mData;
};

// Result without a value.
class Status {
public:
    Status() = default;
    Status(Error error) : mError(std::move(error)), mOk(false) {}
    static Status success() { return {}; }
    bool ok() const { return mOk; }
    explicit operator bool() const { return mOk; }
    const Error& error() const { return mError; }

private:
    Error mError;
    bool mOk = true;
};

} // namespace penumbra
