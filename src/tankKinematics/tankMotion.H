// tankKinematics: the general prescribed tank motion.
//
// A rotation centre (origin, tank frame), a list of harmonic components
// (harmonicComponent.H), an optional smooth ramp-up time and an optional
// tabulated 6-DoF series (tableMotion.H). Conventions:
//
// - Every component's signal s(t) is multiplied by the ramp r(t) of
//   motionSignal.H (rampTime T > 0; r = 1 without a ramp), derivatives by
//   the product rule. The ramp does not act on the table, which is data.
// - Translations add up (components, then the table) and move the rotation
//   centre: x = origin + d(t) + R (p0 - origin).
// - Rotations are about axes fixed in the lab (the tank frame at t = 0) and
//   compose in listed order, the first listed applied first, the table
//   rotation last:  R = R_table R_n ... R_2 R_1.
// - Angular velocity and acceleration of the composition are exact:
//   omega = w_table + R_table sum_k (R_n ... R_k+1) theta_k' a_k, and
//   omegaDot its time derivative (angularMotion.H, compose).
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_tankMotion_H
#define tankKinematics_tankMotion_H

#include "motionLaw.H"
#include "motionSignal.H"
#include "angularMotion.H"
#include "harmonicComponent.H"
#include "tableMotion.H"

#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

namespace tankKinematics
{

class TankMotion
:
    public MotionLaw
{
    Vector origin_;
    std::vector<HarmonicComponent> components_;
    double rampTime_;
    std::shared_ptr<const TableMotion> table_;      // null: no table

public:

    // origin: rotation centre (tank frame); rampTime 0: no ramp.
    // Throws std::invalid_argument on a negative rampTime, on no motion at
    // all, and, without a ramp, on a component that is not zero at t = 0
    // (form sin with a phase other than 0 or 180 degrees).
    TankMotion
    (
        const Vector& origin,
        const std::vector<HarmonicComponent>& components,
        const double rampTime = 0
    )
    :
        origin_(origin),
        components_(components),
        rampTime_(rampTime),
        table_()
    {
        check();
    }

    // As above, with a tabulated motion applied after the components.
    TankMotion
    (
        const Vector& origin,
        const std::vector<HarmonicComponent>& components,
        const double rampTime,
        const MotionTable& table
    )
    :
        origin_(origin),
        components_(components),
        rampTime_(rampTime),
        table_(new TableMotion(table))
    {
        check();
    }

    const Vector& origin() const { return origin_; }
    const std::vector<HarmonicComponent>& components() const
    {
        return components_;
    }
    double rampTime() const { return rampTime_; }
    bool hasTable() const { return bool(table_); }
    const TableMotion& table() const { return *table_; }

    State state(const double t) const override
    {
        const Signal ramp(rampSignal(t, rampTime_));

        Vector d, v, a;
        AngularMotion rot;

        for (std::size_t k = 0; k < components_.size(); ++k)
        {
            const HarmonicComponent& c = components_[k];
            const Signal s(ramp*c.signal(t));

            if (c.kind() == ComponentKind::translation)
            {
                d += s.value*c.direction();
                v += s.rate*c.direction();
                a += s.accel*c.direction();
            }
            else
            {
                rot = compose(AngularMotion::about(c.direction(), s), rot);
            }
        }

        if (table_)
        {
            const AngularMotion tableRot(table_->rotation(t));
            Vector td, tv, ta;
            table_->translation(t, tableRot, td, tv, ta);
            d += td;
            v += tv;
            a += ta;
            rot = compose(tableRot, rot);
        }

        State st;
        st.centre = origin_;
        st.translation = d;
        st.velocity = v;
        st.acceleration = a;
        st.R = rot.R;
        st.omega = rot.omega;
        st.omegaDot = rot.omegaDot;
        return st;
    }

    std::string type() const override
    {
        return "tankMotion";
    }

    std::unique_ptr<MotionLaw> clone() const override
    {
        return std::unique_ptr<MotionLaw>(new TankMotion(*this));
    }

private:

    void check() const
    {
        if (!(rampTime_ >= 0) || !std::isfinite(rampTime_))
        {
            throw std::invalid_argument
            (
                "tankKinematics::TankMotion: rampTime must be >= 0"
            );
        }
        if (components_.empty() && !table_)
        {
            throw std::invalid_argument
            (
                "tankKinematics::TankMotion: needs components or a table"
            );
        }
        if (rampTime_ == 0)
        {
            for (std::size_t k = 0; k < components_.size(); ++k)
            {
                if (components_[k].signal(0).value != 0)
                {
                    throw std::invalid_argument
                    (
                        "tankKinematics::TankMotion: a component is not zero"
                        " at t = 0 and there is no ramp"
                    );
                }
            }
        }
    }
};

} // End namespace tankKinematics

#endif
