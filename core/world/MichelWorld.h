#pragma once
// Import of world files of Olivier Michel's Khepera Simulator 2.0 (1996), the simulator the
// paper used, as KSim reads them. Layout of a .world file (text):
//   line 1        "obj,type": obj = 1 when object lines follow, type = the selected object type
//   lines 2-7     for each of the 3 object types its name and an integer default angle
//                 (ignored). KSim's type codes are fixed and it always writes "brick", "lamp",
//                 "cork" in this order; other names or another order are refused
//   bitmap        16 x 500 hexadecimal words, each followed by ',' (any whitespace or line
//                 breaks allowed between words), word-column major: the 500 rows of word column
//                 0 first. Pixel column c (0..511, 2 mm each) is bit (c % 32) of word column
//                 c / 32 (least significant bit first); row r (0..499) is 2 mm high. Words have
//                 up to 16 digits: 64-bit builds of KSim write bits 32..63 as copies of bit 31,
//                 and pixel 31 is set when any bit from 31 up is, as KSim reads it
//   objects       when obj = 1: lines "type,x,y,alpha_deg,hasNext" (mm, degrees), the last with
//                 hasNext = 0; type 0 brick, 1 lamp on, 2 cork, 3 lamp off. The first may follow
//                 the last bitmap word on the same line.
// Michel's frame is the screen's: x right, y DOWN, origin top-left, 1000 x 1000 mm. We convert
// to ours (origin lower-left, y up): x_m = x / 1000, y_m = 1 - y / 1000, angle = -alpha.
// KSim's robot senses and collides with the bitmap alone (its "scan" button draws every object
// into it), so the bitmap is the obstacles: its set pixels become solid Rect objects, runs of
// set bits per row merged with identical runs on the following rows into larger rectangles
// (columns 500..511 lie outside the world and are ignored). The object list becomes non-solid
// markers with their Michel sizes (brick 50 x 20 mm with the 50 mm side along x at alpha = 0,
// lamp 34 x 34 mm, cork 16 x 16 mm): a lamp is a light source (lit for type 1, dark for type 3)
// but an obstacle only through its pixels, and a brick or cork never scanned is no obstacle. A
// marker that overhangs the world's edge is shrunk about its centre to fit.
#include <QByteArray>
#include <QString>

#include "world/World.h"

namespace arbib {

/// Parses a Michel .world file; `source` names it in errors ("FILE: line N: problem").
/// Lenient on whitespace and line endings, strict on structure. Throws InputError.
World importMichelWorld(const QByteArray& data, const QString& source);
/// Reads and imports a .world file; the world is named after the file's base name.
World importMichelWorldFile(const QString& path);

}  // namespace arbib
