// SPDX-License-Identifier: GPL-3.0-or-later
#include "modulepalette.h"

#include "render/modulecolors.h"

#include <algorithm>

namespace loco {

QColor moduleColor(int id)
{
    const auto rgb = moduleRgb(id);
    return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]), static_cast<float>(rgb[2]));
}

QColor moduleLineColor(int id)
{
    const QColor c = moduleColor(id);
    return QColor::fromHsvF(c.hsvHueF(), std::min(1.0f, c.hsvSaturationF() * 2.0f), c.valueF() * 0.72f);
}

} // namespace loco
