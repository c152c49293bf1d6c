// SPDX-License-Identifier: GPL-3.0-or-later
#include "plantfactory.h"

#include "sim/servoeffectplant.h"
#include "sim/steppingsession.h"

#ifdef LOCO_HAVE_MUJOCO
#include "mujocoplant.h"
#endif

namespace loco {

std::optional<Engine> engineFromName(const std::string &name)
{
    if (name == "ode")
        return Engine::Ode;
    if (name == "mujoco")
        return Engine::Mujoco;
    return std::nullopt;
}

const char *engineName(Engine engine)
{
    return engine == Engine::Ode ? "ode" : "mujoco";
}

bool engineAvailable(Engine engine)
{
#ifdef LOCO_HAVE_MUJOCO
    (void)engine;
    return true;
#else
    return engine == Engine::Ode;
#endif
}

Result<std::unique_ptr<RobotPlant>> makePlant(Engine engine, const Organism &organism,
                                              const std::optional<RobotProfile> &profile)
{
    const SimConfig config = profile ? profile->config : SimConfig{};
    const ModuleScales scales = profile ? profile->scales : ModuleScales{};
    std::unique_ptr<RobotPlant> plant;
    if (engine == Engine::Ode) {
        plant = std::make_unique<SteppingSession>(organism, config, FailureScenario{}, scales);
    } else {
#ifdef LOCO_HAVE_MUJOCO
        auto mujoco = MujocoPlant::create(organism, config, FailureScenario{}, scales,
                                          profile ? profile->servoKv : std::nullopt);
        if (!mujoco)
            return mujoco.error();
        plant = std::move(*mujoco);
#else
        return plainError("this loco-robotd was built without MuJoCo (Debian libmujoco-dev): no --engine mujoco");
#endif
    }
    if (profile && profile->effects.any())
        plant = std::make_unique<ServoEffectPlant>(std::move(plant), profile->effects);
    return plant;
}

} // namespace loco
