#pragma once
// A number no other object of the process has had or will get: a fresh value from one atomic
// counter at every construction and at every copy or move assignment, and for the source of a
// move too (its contents changed). Never 0, never reused, so an object built at a freed one's
// address (or one whose contents were replaced) is never mistaken for the old one, which an
// address cannot promise (the ABA problem). Scene carries one as its identity().

#include <cstdint>

namespace penumbra {

class UniqueSerial {
public:
    UniqueSerial() : mValue(next()) {}
    UniqueSerial(const UniqueSerial&) : mValue(next()) {}
    UniqueSerial(UniqueSerial&& other) noexcept : mValue(next()) { other.mValue = next(); }
    UniqueSerial& operator=(const UniqueSerial&) {
        mValue = next();
        return *this;
    }
    UniqueSerial& operator=(UniqueSerial&& other) noexcept {
        mValue = next();
        other.mValue = next();
        return *this;
    }

    uint64_t value() const { return mValue; }

    // The next value of the process-wide counter (thread-safe; 1 first).
    static uint64_t next() noexcept;

private:
    uint64_t mValue;
};

} // namespace penumbra
