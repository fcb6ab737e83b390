#include "robot/KheperaParams.h"

#include <cstring>
#include <initializer_list>

namespace arbib {

const char* toString(ContactModel model) {
    switch (model) {
        case ContactModel::KSim:
            return "ksim";
        case ContactModel::Friction:
            return "friction";
        case ContactModel::Slide:
            return "slide";
    }
    return "ksim";
}

bool contactModelFromString(const char* name, ContactModel& out) {
    for (ContactModel m : {ContactModel::KSim, ContactModel::Friction, ContactModel::Slide}) {
        if (std::strcmp(name, toString(m)) == 0) {
            out = m;
            return true;
        }
    }
    return false;
}

}  // namespace arbib
