// Fuzz target: the evolution configuration reader (docs/evolution.md).
#include "FuzzSupport.h"
#include "evolution/EvolutionConfig.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const QByteArray input = arbib::fuzz::bytes(data, size);
        const arbib::EvolutionConfig c =
            arbib::parseEvolutionConfig(input, QStringLiteral("fuzz.json"));
        const QByteArray written = arbib::evolutionConfigBytes(c);
        const arbib::EvolutionConfig again =
            arbib::parseEvolutionConfig(written, QStringLiteral("again.json"));
        if (arbib::evolutionConfigBytes(again) != written)
            arbib::fuzz::fail("config round trip changed it");
    } catch (const arbib::InputError&) {
    }
    return 0;
}
