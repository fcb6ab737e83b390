#pragma once
// Shared checks of the fuzz targets: bad input must end in InputError (anything else escaping
// is a bug), and whatever a reader accepts must survive a write/read round trip unchanged.
#include <QByteArray>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "util/InputError.h"

namespace arbib::fuzz {

inline QByteArray bytes(const std::uint8_t* data, std::size_t size) {
    return QByteArray(reinterpret_cast<const char*>(data), static_cast<int>(size));
}

/// Aborts (a crash for libFuzzer) with a message.
[[noreturn]] inline void fail(const char* what) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what);
    std::abort();
}

/// Runs parse(input); if it succeeds, checks parse(write(result)) == result.
template <typename Parse, typename Write>
void checkReader(const QByteArray& input, Parse parse, Write write) {
    try {
        const auto value = parse(input);
        const QByteArray again = write(value);
        if (!(parse(again) == value))
            fail("round trip changed the value");
    } catch (const InputError&) {
        // the expected outcome for malformed input
    }
}

}  // namespace arbib::fuzz
