// Fuzz target: the world file reader (docs/world-format.md).
#include "FuzzSupport.h"
#include "world/WorldJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    arbib::fuzz::checkReader(
        arbib::fuzz::bytes(data, size),
        [](const QByteArray& b) { return arbib::parseWorld(b, QStringLiteral("fuzz.json")); },
        [](const arbib::World& w) { return arbib::worldToJson(w); });
    return 0;
}
