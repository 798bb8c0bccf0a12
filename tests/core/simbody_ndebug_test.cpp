// Guards the Simbody/NDEBUG trap: Debian's Simbody is built without NDEBUG and some class
// layouts depend on it, so a translation unit that includes Simbody under -DNDEBUG crashes
// once a discrete variable is used. This builds a small system whose custom force keeps
// its value in a discrete variable allocated in realizeTopology (the pattern locosim's
// controllers use), realises and steps it, and checks the motion against the analytic one.
#include <gtest/gtest.h>

#include <Simbody.h>

namespace {

/// A constant force along the slider, read from a discrete variable of the State.
class DiscreteForce : public SimTK::Force::Custom::Implementation {
 public:
  explicit DiscreteForce(SimTK::GeneralForceSubsystem& forces) : forces_(forces) {}
  void realizeTopology(SimTK::State& state) const override {
    index_ = forces_.allocateDiscreteVariable(state, SimTK::Stage::Dynamics, new SimTK::Value<double>(200.0));
  }
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                 SimTK::Vector& mobility_forces) const override {
    mobility_forces[0] += SimTK::Value<double>::downcast(forces_.getDiscreteVariable(state, index_)).get();
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::GeneralForceSubsystem& forces_;
  mutable SimTK::DiscreteVariableIndex index_;
};

TEST(SimbodyBuild, NdebugIsNotDefined) {
#ifdef NDEBUG
  FAIL() << "NDEBUG is defined: Debian's Simbody headers must be compiled without it";
#else
  SUCCEED();
#endif
}

TEST(SimbodyBuild, DiscreteVariableSystemRealisesAndSteps) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Body::Rigid body(SimTK::MassProperties(100.0, SimTK::Vec3(0), SimTK::UnitInertia(1.0)));
  SimTK::MobilizedBody::Slider slider(matter.Ground(), SimTK::Transform(), body, SimTK::Transform());
  SimTK::Force::Custom push(forces, new DiscreteForce(forces));
  SimTK::State state = system.realizeTopology();
  system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_NEAR(slider.getOneUDot(state, 0), 2.0, 1e-12);  // F/m
  SimTK::RungeKutta2Integrator integrator(system);
  integrator.setFixedStepSize(1e-3);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  stepper.stepTo(0.1);
  // a = F/m = 2 m/s², so x = a·t²/2 = 0.01 m at t = 0.1 s (exact for RK2 on constant force).
  EXPECT_NEAR(slider.getOneQ(stepper.getState(), 0), 0.01, 1e-9);
}

}  // namespace
