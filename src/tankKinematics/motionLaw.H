// tankKinematics: abstract prescribed tank motion.
//
// A law gives, at any time t >= 0, the rigid State relative to the tank as
// built at t = 0. Every law returns the identity map at t = 0 so that the
// tank starts where its mesh and particles are.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_motionLaw_H
#define tankKinematics_motionLaw_H

#include "tankState.H"

#include <memory>
#include <string>

namespace tankKinematics
{

class MotionLaw
{
public:

    virtual ~MotionLaw()
    {}

    // Rigid state at time t (s).
    virtual State state(const double t) const = 0;

    // Keyword of the law: swayMotion, pitchMotion or tankMotion.
    virtual std::string type() const = 0;

    virtual std::unique_ptr<MotionLaw> clone() const = 0;
};

} // End namespace tankKinematics

#endif
