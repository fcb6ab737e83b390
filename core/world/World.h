#pragma once
// An arena for the simulated Khepera: a rectangle of free floor with objects. Every object is an
// oriented rectangle (walls, bricks, lamps, corks and free rectangles differ in their default
// size and role). SI units: metres and radians, world frame with the origin at the arena's
// lower-left corner, x right, y up, angles counter-clockwise from +x.
// A solid object (the default) is an obstacle; a non-solid one is only a marker that the robot
// neither senses nor touches (Michel .world imports: the file's bitmap is the obstacles, its
// object list the markers). A lit lamp is a light source whether solid or not. The JSON format
// is docs/world-format.md.
#include <QString>
#include <vector>

#include "types/Pose.h"

namespace arbib {

enum class ObjectKind { Wall, Brick, Lamp, Cork, Rect };

/// Default sizes (Michel 1996): brick 20 x 50 mm, lamp 34 x 34 mm, cork 16 x 16 mm.
struct ObjectSize {
    double length = 0.0;  ///< along the object's own x axis (m)
    double width = 0.0;   ///< along its y axis (m)
};
ObjectSize defaultSize(ObjectKind kind);

struct WorldObject {
    int id = 0;  ///< stable id within the world, > 0
    ObjectKind kind = ObjectKind::Brick;
    double x = 0.0, y = 0.0;  ///< centre (m)
    double angle = 0.0;       ///< rotation of the length axis from +x (rad)
    double length = 0.05;     ///< m
    double width = 0.02;      ///< m
    bool lampOn = true;       ///< lamps only: emitting light
    /// An obstacle for the robot's body, IR sensors and light occlusion; false: a marker only.
    bool solid = true;
};

class World {
public:
    QString name;
    double width = 1.0;   ///< arena size along x (m)
    double height = 1.0;  ///< along y (m)
    /// True: the arena's border is solid (the robot is kept inside). The built-in worlds also
    /// carry explicit Wall objects; the border is a safety net for imported worlds.
    bool solidBorder = true;
    std::vector<WorldObject> objects;
    Pose robotStart{0.5, 0.5, 1.5707963267948966};

    /// Adds an object, assigning a fresh id when o.id == 0; returns the id.
    int add(WorldObject o);
    bool remove(int id);
    const WorldObject* find(int id) const;
    WorldObject* find(int id);
    int nextId() const;

    /// Problems (NaN, non-positive sizes, objects outside the arena, duplicate ids); empty = valid.
    std::vector<QString> validate() const;
    /// Exact equality of every field (lampOn compared for lamps only).
    bool operator==(const World& o) const;
    bool operator!=(const World& o) const { return !(*this == o); }
};

/// Lower-case name used in files and the UI: "wall", "brick", "lamp", "cork", "rect".
QString toString(ObjectKind k);
/// Inverse of toString(); false (and `out` untouched) for an unknown name.
bool objectKindFromString(const QString& name, ObjectKind& out);
/// All kinds, in enum order.
std::vector<ObjectKind> allObjectKinds();

/// Tolerance (m) with which validate() accepts corners on or just beyond the arena border, so
/// that walls built with cos/sin of right angles are not rejected for rounding.
constexpr double kArenaTolerance = 1e-9;

}  // namespace arbib
