// Fuzz target: the network file reader (docs/network-format.md).
#include "FuzzSupport.h"
#include "network/NetworkJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    arbib::fuzz::checkReader(
        arbib::fuzz::bytes(data, size),
        [](const QByteArray& b) { return arbib::parseNetwork(b, QStringLiteral("fuzz.json")); },
        [](const arbib::Network& n) { return arbib::networkToJson(n); });
    return 0;
}
