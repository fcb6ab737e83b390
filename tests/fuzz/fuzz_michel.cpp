// Fuzz target: the import of Michel's .world files. An imported world must also be a valid
// world that the JSON writer and reader keep unchanged.
#include "FuzzSupport.h"
#include "world/MichelWorld.h"
#include "world/WorldJson.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const arbib::World w =
            arbib::importMichelWorld(arbib::fuzz::bytes(data, size), QStringLiteral("fuzz.world"));
        if (!w.validate().empty())
            arbib::fuzz::fail("imported world does not validate");
        if (!(arbib::parseWorld(arbib::worldToJson(w), QStringLiteral("again.json")) == w)) {
            arbib::fuzz::fail("imported world does not round-trip through JSON");
        }
    } catch (const arbib::InputError&) {
    }
    return 0;
}
