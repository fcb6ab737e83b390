#pragma once
// Reading and writing worlds as JSON ("format": "arbib-world", "version": 1), specified in
// docs/world-format.md. Keys carry their units (x_m, angle_rad, ...). Reading is strict: any
// malformed document throws InputError naming the file and the JSON path of the bad key.
#include <QByteArray>
#include <QString>

#include "world/World.h"

namespace arbib {

/// Largest number of objects a world file may hold.
constexpr int kMaxWorldObjects = 100000;

/// Parses a world document; `source` names it in error messages. The result passes
/// World::validate(). Throws InputError.
World parseWorld(const QByteArray& data, const QString& source);
/// Reads and parses a world file. Throws InputError naming `path`.
World readWorldFile(const QString& path);
/// Serialises a world (round-trip exact: parseWorld(worldToJson(w)) == w).
QByteArray worldToJson(const World& world);
/// Writes a world file atomically. Throws InputError naming `path` on failure.
void writeWorldFile(const QString& path, const World& world);

}  // namespace arbib
