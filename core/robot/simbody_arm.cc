#include "core/robot/simbody_arm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Simbody.h>

namespace acrl {
namespace {

using SimTK::Real;

// The inputs of one control step, shared with the force and motion elements. They change only
// between steps, and the integrator is restarted from the current state each time.
struct StepInputs {
  double leftCommand = 0.0;  // elbow roll, robot convention
  // the right elbow's segment over [t0, t0 + dt]: from q0 at speed v0 to q1 at speed v1
  double t0 = 0.0, dt = 1.0;
  double q0 = 0.0, q1 = 0.0, v0 = 0.0, v1 = 0.0;
};

// Right elbow: a cubic Hermite segment per step through the targets, ending each step at the
// segment's mean speed. Position and speed are continuous across steps, which a prescribed
// motion needs: a speed jump at a step boundary would be a velocity the integrator can never
// reach, and its error control would stall there.
class RightElbowMotion final : public SimTK::Motion::Custom::Implementation {
 public:
  explicit RightElbowMotion(const StepInputs* in) : m_in(in) {}
  Implementation* clone() const override { return new RightElbowMotion(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override {
    return SimTK::Motion::Position;
  }
  void calcPrescribedPosition(const SimTK::State& s, int, Real* q) const override {
    const double u = phase(s);
    const double u2 = u * u, u3 = u2 * u;
    q[0] = (2 * u3 - 3 * u2 + 1) * m_in->q0 + (u3 - 2 * u2 + u) * m_in->dt * m_in->v0 +
           (-2 * u3 + 3 * u2) * m_in->q1 + (u3 - u2) * m_in->dt * m_in->v1;
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int, Real* qdot) const override {
    const double u = phase(s);
    const double u2 = u * u;
    qdot[0] = ((6 * u2 - 6 * u) * m_in->q0 + (3 * u2 - 4 * u + 1) * m_in->dt * m_in->v0 +
               (-6 * u2 + 6 * u) * m_in->q1 + (3 * u2 - 2 * u) * m_in->dt * m_in->v1) /
              m_in->dt;
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int, Real* qdotdot) const override {
    const double u = phase(s);
    qdotdot[0] = ((12 * u - 6) * m_in->q0 + (6 * u - 4) * m_in->dt * m_in->v0 +
                  (-12 * u + 6) * m_in->q1 + (6 * u - 2) * m_in->dt * m_in->v1) /
                 (m_in->dt * m_in->dt);
  }

 private:
  double phase(const SimTK::State& s) const {
    return std::clamp((s.getTime() - m_in->t0) / m_in->dt, 0.0, 1.0);
  }
  const StepInputs* m_in;
};

// Left elbow servo (see SimbodyArmConfig).
class LeftElbowServo final : public SimTK::Force::Custom::Implementation {
 public:
  LeftElbowServo(const SimTK::MobilizedBody& pin, const StepInputs* in, double kp, double kd,
                 double torqueLimit, double speedLimit)
      : m_pin(pin), m_in(in), m_kp(kp), m_kd(kd), m_torqueLimit(torqueLimit),
        m_speedLimit(speedLimit) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    const double q = m_pin.getOneQ(s, SimTK::MobilizerQIndex(0));
    const double u = m_pin.getOneU(s, SimTK::MobilizerUIndex(0));
    const double speed = std::clamp(m_kp / m_kd * (m_in->leftCommand - q), -m_speedLimit, m_speedLimit);
    const double torque = std::clamp(m_kd * (speed - u), -m_torqueLimit, m_torqueLimit);
    m_pin.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), torque, mobilityForces);
  }
  Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody m_pin;
  const StepInputs* m_in;
  double m_kp, m_kd, m_torqueLimit, m_speedLimit;
};

SimTK::Transform toSimbody(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d r = t.rotation();
  SimTK::Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  const Eigen::Vector3d p = t.translation();
  return SimTK::Transform(SimTK::Rotation(m, true), SimTK::Vec3(p.x(), p.y(), p.z()));
}

Eigen::Isometry3d toEigen(const SimTK::Transform& t) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = t.R().asMat33()(i, j);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = r;
  out.translation() = Eigen::Vector3d(t.p()[0], t.p()[1], t.p()[2]);
  return out;
}

// Mass properties about the body origin (the joint), from the COM-frame inertia.
SimTK::MassProperties massProperties(const LinkInertial& link) {
  const SimTK::Vec3 com(link.comM[0], link.comM[1], link.comM[2]);
  const SimTK::Inertia aboutCom(link.ixx, link.iyy, link.izz, link.ixy, link.ixz, link.iyz);
  return SimTK::MassProperties(link.massKg, com, aboutCom.shiftFromMassCenter(com, link.massKg));
}

// Forearm and hand as one body, about the elbow (the forearm frame's origin): masses add, and
// the hand's inertia about its wrist origin is shifted to the elbow.
SimTK::MassProperties forearmWithHand(const ArmSideModel& side) {
  const SimTK::MassProperties forearm = massProperties(side.forearm);
  const SimTK::MassProperties hand =
      massProperties(side.hand).calcShiftedMassProps(SimTK::Vec3(-side.lowerArmLengthM, 0, 0));
  const double mass = forearm.getMass() + hand.getMass();
  const SimTK::Vec3 com =
      (forearm.getMass() * forearm.getMassCenter() + hand.getMass() * hand.getMassCenter()) / mass;
  return SimTK::MassProperties(mass, com, forearm.getInertia() + hand.getInertia());
}

}  // namespace

struct SimbodyArm::Impl {
  ArmModel model;
  StepInputs inputs;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Pin leftElbow, rightElbow;  // handles into the matter subsystem
  SimTK::State initialState;
  std::unique_ptr<SimTK::Integrator> integrator;
  int substeps = 0;

  explicit Impl(const ArmModel& m) : model(m) {}
};

SimbodyArm::SimbodyArm(const ArmModel& model, const SimbodyArmConfig& config)
    : m_config(config), m_impl(std::make_unique<Impl>(model)) {
  if (!(config.stepSeconds > 0 && config.servoStiffness > 0 && config.servoDamping > 0 &&
        config.stopStiffness > 0 && config.stopDissipation >= 0 && config.accuracy > 0))
    throw std::invalid_argument("simbody arm: step, gains, stop stiffness and accuracy must be positive");
  Impl& s = *m_impl;
  SimTK::Force::Gravity(s.forces, s.matter, SimTK::Vec3(0, 0, -config.gravity));

  // the torso is welded to the ground: build the arms on the ground body in the torso frame
  SimTK::MobilizedBody& torso = s.matter.updGround();
  const auto buildSide = [&](const ArmSideModel& side, SimTK::MobilizedBody::Pin& elbow) {
    const SimTK::Transform jointFrame = toSimbody(shoulderFrame(side) * elbowJointFrame(side));
    // the hand is welded to the forearm (the wrist holds still): one rigid body carries both,
    // which is the same physics with half the bodies to realise
    SimTK::Body::Rigid forearmBody(forearmWithHand(side));
    elbow = SimTK::MobilizedBody::Pin(torso, jointFrame, forearmBody, SimTK::Transform());
    SimTK::Force::MobilityLinearStop(s.forces, elbow, SimTK::MobilizerQIndex(0),
                                     config.stopStiffness, config.stopDissipation,
                                     side.elbowLowerRad, side.elbowUpperRad);
  };
  buildSide(model.left, s.leftElbow);
  buildSide(model.right, s.rightElbow);

  SimTK::Motion::Custom(s.rightElbow, new RightElbowMotion(&s.inputs));
  SimTK::Force::Custom(s.forces, new LeftElbowServo(s.leftElbow, &s.inputs, config.servoStiffness,
                                                    config.servoDamping, model.left.torqueLimitNm,
                                                    model.left.speedLimitRadPerS));
  s.initialState = s.system.realizeTopology();
  s.integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(s.system);
  s.integrator->setAccuracy(config.accuracy);  // before initialize(): it is read there
  reset(0.35, 0.35);
}

SimbodyArm::~SimbodyArm() = default;

void SimbodyArm::reset(double leftRad, double rightRad) {
  Impl& s = *m_impl;
  const double leftRoll = std::clamp(s.model.left.rollFromFlexion(leftRad), s.model.left.elbowLowerRad,
                                     s.model.left.elbowUpperRad);
  const double rightRoll = s.model.right.rollFromFlexion(rightRad);
  s.inputs = {leftRoll, 0.0, m_config.stepSeconds, rightRoll, rightRoll, 0.0, 0.0};
  SimTK::State state = s.initialState;
  state.setTime(0.0);
  s.leftElbow.setOneQ(state, SimTK::MobilizerQIndex(0), leftRoll);
  s.leftElbow.setOneU(state, SimTK::MobilizerUIndex(0), 0.0);
  s.system.realize(state, SimTK::Stage::Position);
  s.integrator->initialize(state);
  s.substeps = 0;
}

void SimbodyArm::step(double leftCommandRad, double rightTargetRad) {
  Impl& s = *m_impl;
  const ArmSideModel& left = s.model.left;
  StepInputs& in = s.inputs;
  const double t0 = s.integrator->getTime(), t1 = t0 + m_config.stepSeconds;
  in.leftCommand =
      std::clamp(left.rollFromFlexion(leftCommandRad), left.elbowLowerRad, left.elbowUpperRad);
  in.q0 = in.q1;
  in.v0 = in.v1;
  in.q1 = s.model.right.rollFromFlexion(rightTargetRad);
  in.v1 = (in.q1 - in.q0) / m_config.stepSeconds;
  in.t0 = t0;
  in.dt = m_config.stepSeconds;
  const int before = s.integrator->getNumStepsTaken();
  // the step's start, in case the integrator has to be restarted from it
  const SimTK::State& now = s.integrator->getState();
  const double startTime = now.getTime();
  const double startQ = s.leftElbow.getOneQ(now, SimTK::MobilizerQIndex(0));
  const double startU = s.leftElbow.getOneU(now, SimTK::MobilizerUIndex(0));
  try {
    // the inputs changed under the integrator's feet: discard what it cached
    s.integrator->updAdvancedState().invalidateAllCacheAtOrAbove(SimTK::Stage::Time);
    s.integrator->reinitialize(SimTK::Stage::Time, false);
    advanceTo(t1);
  } catch (const SimTK::Exception::Base&) {
    // a violent input (a right target far from the last) can stall the restarted error
    // control; a full restart from the step's start state always gets through
    SimTK::State start = s.initialState;
    start.setTime(startTime);
    s.leftElbow.setOneQ(start, SimTK::MobilizerQIndex(0), startQ);
    s.leftElbow.setOneU(start, SimTK::MobilizerUIndex(0), startU);
    s.system.realize(start, SimTK::Stage::Position);
    s.integrator->initialize(start);
    advanceTo(t1);
  }
  s.substeps = s.integrator->getNumStepsTaken() - before;
}

void SimbodyArm::advanceTo(double t1) {
  SimTK::Integrator& integ = *m_impl->integrator;
  // the first stepTo after initialize() or reinitialize() may return without advancing
  for (int tries = 0; integ.getTime() < t1 - 1e-12; ++tries) {
    if (tries == 1000) throw std::runtime_error("simbody arm: the integrator makes no progress");
    integ.stepTo(t1);
  }
}

double SimbodyArm::leftAngle() const {
  const Impl& s = *m_impl;
  return s.model.left.flexionFromRoll(s.leftElbow.getOneQ(s.integrator->getState(), SimTK::MobilizerQIndex(0)));
}

double SimbodyArm::rightAngle() const {
  const Impl& s = *m_impl;
  return s.model.right.flexionFromRoll(s.rightElbow.getOneQ(s.integrator->getState(), SimTK::MobilizerQIndex(0)));
}

double SimbodyArm::leftSpeed() const {
  const Impl& s = *m_impl;
  return s.model.left.flexionFromRoll(s.leftElbow.getOneU(s.integrator->getState(), SimTK::MobilizerUIndex(0)));
}

namespace {

ArmFrames framesOf(const SimTK::State& state, const ArmSideModel& side,
                   const SimTK::MobilizedBody& elbow) {
  ArmFrames f;
  f.upperArm = shoulderFrame(side);  // held still
  f.forearm = toEigen(elbow.getBodyTransform(state));
  f.hand = f.forearm * Eigen::Translation3d(side.lowerArmLengthM, 0.0, 0.0);  // welded wrist
  f.handPoint = f.hand * Eigen::Vector3d(side.handOffsetXM, 0.0, side.handOffsetZM);
  return f;
}

}  // namespace

ArmFrames SimbodyArm::leftFrames() const {
  const Impl& s = *m_impl;
  return framesOf(s.integrator->getState(), s.model.left, s.leftElbow);
}

ArmFrames SimbodyArm::rightFrames() const {
  const Impl& s = *m_impl;
  return framesOf(s.integrator->getState(), s.model.right, s.rightElbow);
}

int SimbodyArm::lastSubsteps() const { return m_impl->substeps; }

}  // namespace acrl
