#pragma once
// The worlds that ship with the program, and the one entry point that turns a name or a path
// into a World. Layouts are described in docs/world-format.md ("Built-in worlds").
#include <QString>
#include <QStringList>

#include "world/World.h"

namespace arbib {

/// "arena" (default): a 1 m x 1 m square walled by four 10 mm Wall objects, six bricks in the
/// interior at least 0.2 m from every wall so a robot can follow all walls.
/// "lamps": the same arena with a 2 x 2 cluster of lit lamps in the upper-left area, about
/// 0.15 m from the left and top walls.
/// Both start the robot at (0.93, 0.12) facing up (+y), lower right as in the paper's Figure 7,
/// its right side 32.5 mm from the right wall (within reach of its right IR sensor).
/// Throws InputError for an unknown name.
World builtinWorld(const QString& name);
QStringList builtinWorldNames();
/// The default world's name ("arena").
QString defaultWorldName();

/// A built-in name, else a file: *.json is read as an arbib-world file, *.world is imported
/// as a Michel Khepera Simulator world. Throws InputError naming the file.
World loadWorld(const QString& nameOrPath);

}  // namespace arbib
