#include "core/robot/simbody_arm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Simbody.h>

namespace acrl {
namespace {

using SimTK::Real;

// The inputs of one control step, shared with the force and motion elements. They change only
// between steps, except the servo's torque, which changes between ticks; Runge-Kutta-Merson is
// restarted from the current state at each change.
struct StepInputs {
  double leftCommand = 0.0;  // elbow roll, robot convention
  double leftTorque = 0.0;   // the servo's torque, held over the present tick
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

// Left elbow servo (see SimbodyArmConfig): the torque it holds over the next tick, from the
// angle and speed measured at the tick's start.
struct ServoLaw {
  double kd, timeConstant, torqueLimit, speedLimit;
  double operator()(double command, double q, double u) const {
    const double speed = std::clamp((command - q) / timeConstant, -speedLimit, speedLimit);
    return std::clamp(kd * (speed - u), -torqueLimit, torqueLimit);
  }
};

// The servo's motor: applies the held torque to the left elbow.
class LeftElbowMotor final : public SimTK::Force::Custom::Implementation {
 public:
  LeftElbowMotor(const SimTK::MobilizedBody& pin, const StepInputs* in) : m_pin(pin), m_in(in) {}

  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobilityForces) const override {
    m_pin.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), m_in->leftTorque, mobilityForces);
  }
  Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody m_pin;
  const StepInputs* m_in;
};

// Partial derivatives in q and u of Force::MobilityLinearStop's generalised force, from the law
// in its documentation: f = min(0, -k·x·(1 + d·qdot)) above the upper bound (x = q - high),
// max(0, -k·x·(1 - d·qdot)) below the lower one (x = q - low), 0 in between.
struct StopSlope {
  double dq = 0.0, du = 0.0;
};
StopSlope stopSlope(double q, double u, double low, double high, double k, double d) {
  if (q > high) {
    const double x = q - high;
    if (-k * x * (1 + d * u) < 0) return {-k * (1 + d * u), -k * x * d};
  } else if (q < low) {
    const double x = q - low;
    if (-k * x * (1 - d * u) > 0) return {-k * (1 - d * u), k * x * d};
  }
  return {};
}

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
  ServoLaw servo{};
  double leftInertia = 0.0;  // the left pin's entry of the mass matrix, kg·m² (constant)
  // kServoTick's state, realised through Position between control steps
  SimTK::State state;
  // Runge-Kutta-Merson: the integrator owns the state instead
  std::unique_ptr<SimTK::Integrator> integrator;
  int substeps = 0;
  int realizations = 0;

  const SimTK::State& current() const { return integrator ? integrator->getState() : state; }
  // u-dot of the left elbow at (q, u) with the present inputs, realised by Simbody
  double leftAcceleration(double q, double u);

  explicit Impl(const ArmModel& m) : model(m) {}
};

namespace {

// A SimTK exception leaves the arm at this boundary as a plain message: its own text runs to
// many lines of Simbody's internals, so only the first is kept.
[[noreturn]] void throwSimbodyFailure(const char* what, const SimTK::Exception::Base& e) {
  std::string message = e.getMessage();
  if (const auto end = message.find('\n'); end != std::string::npos) message.resize(end);
  throw std::runtime_error(std::string("simbody arm: Simbody cannot ") + what +
                           " with this robot model (" + message + ")");
}

}  // namespace

SimbodyArm::SimbodyArm(const ArmModel& model, const SimbodyArmConfig& config) try
    : m_config(config), m_impl(std::make_unique<Impl>(model)) {
  if (!(config.stepSeconds > 0 && config.servoTicks > 0 && config.servoTimeConstant > 0 &&
        config.servoSpeedGain > 0 && config.stopStiffness > 0 && config.stopDissipation >= 0 &&
        config.accuracy > 0))
    throw std::invalid_argument(
        "simbody arm: step, servo ticks and gains, stop stiffness and accuracy must be positive");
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
  SimTK::Force::Custom(s.forces, new LeftElbowMotor(s.leftElbow, &s.inputs));
  s.initialState = s.system.realizeTopology();
  {
    SimTK::State probe = s.initialState;
    s.system.realize(probe, SimTK::Stage::Position);
    SimTK::Matrix m;
    s.matter.calcM(probe, m);
    const int i = s.leftElbow.getFirstUIndex(probe);
    s.leftInertia = m(i, i);
  }
  const double tick = config.stepSeconds / config.servoTicks;
  s.servo = {config.servoSpeedGain * s.leftInertia / tick, config.servoTimeConstant,
             model.left.torqueLimitNm, model.left.speedLimitRadPerS};
  if (config.stepper == SimbodyStepper::kRungeKuttaMerson) {
    s.integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(s.system);
    s.integrator->setAccuracy(config.accuracy);  // before initialize(): it is read there
    // stop on each tick exactly: the servo's torque changes there, and an interpolated state
    // would start the next tick from a point the trajectory never passed
    s.integrator->setAllowInterpolation(false);
  }
  reset(0.35, 0.35);
} catch (const SimTK::Exception::Base& e) {
  throwSimbodyFailure("build the arm", e);
}

SimbodyArm::~SimbodyArm() = default;

void SimbodyArm::reset(double leftRad, double rightRad) {
  Impl& s = *m_impl;
  const double leftRoll = std::clamp(s.model.left.rollFromFlexion(leftRad),
                                     s.model.left.elbowLowerRad, s.model.left.elbowUpperRad);
  const double rightRoll = s.model.right.rollFromFlexion(rightRad);
  s.inputs = {leftRoll, 0.0, 0.0, m_config.stepSeconds, rightRoll, rightRoll, 0.0, 0.0};
  SimTK::State state = s.initialState;
  state.setTime(0.0);
  s.leftElbow.setOneQ(state, SimTK::MobilizerQIndex(0), leftRoll);
  s.leftElbow.setOneU(state, SimTK::MobilizerUIndex(0), 0.0);
  s.system.prescribe(state);
  s.system.realize(state, SimTK::Stage::Position);
  if (s.integrator)
    s.integrator->initialize(state);
  else
    s.state = state;
  s.substeps = 0;
  s.realizations = 0;
}

void SimbodyArm::step(double leftCommandRad, double rightTargetRad) try {
  Impl& s = *m_impl;
  const ArmSideModel& left = s.model.left;
  StepInputs& in = s.inputs;
  const double t0 = s.current().getTime(), t1 = t0 + m_config.stepSeconds;
  in.leftCommand =
      std::clamp(left.rollFromFlexion(leftCommandRad), left.elbowLowerRad, left.elbowUpperRad);
  in.q0 = in.q1;
  in.v0 = in.v1;
  in.q1 = s.model.right.rollFromFlexion(rightTargetRad);
  in.v1 = (in.q1 - in.q0) / m_config.stepSeconds;
  in.t0 = t0;
  in.dt = m_config.stepSeconds;
  const int ticks = m_config.servoTicks;
  const double h = m_config.stepSeconds / ticks;
  s.substeps = s.realizations = 0;
  for (int i = 0; i < ticks; ++i) {
    const SimTK::State& now = s.current();
    in.leftTorque = s.servo(in.leftCommand, s.leftElbow.getOneQ(now, SimTK::MobilizerQIndex(0)),
                            s.leftElbow.getOneU(now, SimTK::MobilizerUIndex(0)));
    if (s.integrator)
      tickMerson(i + 1 < ticks ? t0 + (i + 1) * h : t1);
    else
      tickFast(h);
  }
  if (!s.integrator) {
    // the state the angles and body frames are read from: the right elbow's q and u at t1
    s.state.setTime(t1);
    s.system.prescribe(s.state);
    ++s.realizations;
  }
} catch (const SimTK::Exception::Base& e) {
  throwSimbodyFailure("simulate a step", e);
}

double SimbodyArm::Impl::leftAcceleration(double q, double u) {
  // the right elbow is not advanced tick by tick: nothing couples it to the left, and it is
  // put where its motion says at the end of the control step
  leftElbow.setOneQ(state, SimTK::MobilizerQIndex(0), q);
  leftElbow.setOneU(state, SimTK::MobilizerUIndex(0), u);
  system.realize(state, SimTK::Stage::Acceleration);
  ++realizations;
  return leftElbow.getOneUDot(state, SimTK::MobilizerUIndex(0));
}

void SimbodyArm::tickFast(double h) {
  // Over a tick the torque is held, so a = udot changes only through gravity and the stops.
  // Newmark with beta = 1/2, gamma = 1, linearised about the tick's start:
  //   dq = h·u + h²/2·(a + jq·dq + ju·du),  du = h·(a + jq·dq + ju·du),
  // jq, ju the stops' slopes over the inertia (0 off the stops: then it is the exact
  // constant-acceleration step). Unconditionally stable for the stiff stops (2·beta >= gamma).
  Impl& s = *m_impl;
  const ArmSideModel& left = s.model.left;
  double q = s.leftElbow.getOneQ(s.state, SimTK::MobilizerQIndex(0));
  double u = s.leftElbow.getOneU(s.state, SimTK::MobilizerUIndex(0));
  const double a = s.leftAcceleration(q, u);
  const StopSlope stop = stopSlope(q, u, left.elbowLowerRad, left.elbowUpperRad,
                                   m_config.stopStiffness, m_config.stopDissipation);
  const double jq = stop.dq / s.leftInertia, ju = stop.du / s.leftInertia;
  // du·(1 - h²/2·jq - h·ju) = h·a + h²·jq·u, from substituting dq = h·u + h/2·du
  const double du = (h * a + h * h * jq * u) / (1.0 - 0.5 * h * h * jq - h * ju);
  q += h * u + 0.5 * h * du;
  u += du;
  s.leftElbow.setOneQ(s.state, SimTK::MobilizerQIndex(0), q);
  s.leftElbow.setOneU(s.state, SimTK::MobilizerUIndex(0), u);
  ++s.substeps;  // the state's time moves to the step's end once, in step()
}

void SimbodyArm::tickMerson(double t1) {
  Impl& s = *m_impl;
  const int before = s.integrator->getNumStepsTaken();
  const int realizationsBefore = s.integrator->getNumRealizations();
  // the tick's start, in case the integrator has to be restarted from it
  const SimTK::State& now = s.current();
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
  s.substeps += s.integrator->getNumStepsTaken() - before;
  s.realizations += s.integrator->getNumRealizations() - realizationsBefore;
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
  return s.model.left.flexionFromRoll(s.leftElbow.getOneQ(s.current(), SimTK::MobilizerQIndex(0)));
}

double SimbodyArm::rightAngle() const {
  const Impl& s = *m_impl;
  return s.model.right.flexionFromRoll(
      s.rightElbow.getOneQ(s.current(), SimTK::MobilizerQIndex(0)));
}

double SimbodyArm::leftSpeed() const {
  const Impl& s = *m_impl;
  return s.model.left.flexionFromRoll(s.leftElbow.getOneU(s.current(), SimTK::MobilizerUIndex(0)));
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
  return framesOf(s.current(), s.model.left, s.leftElbow);
}

ArmFrames SimbodyArm::rightFrames() const {
  const Impl& s = *m_impl;
  return framesOf(s.current(), s.model.right, s.rightElbow);
}

int SimbodyArm::lastSubsteps() const { return m_impl->substeps; }

int SimbodyArm::lastRealizations() const { return m_impl->realizations; }

double SimbodyArm::servoStiffness() const { return m_impl->servo.kd / m_impl->servo.timeConstant; }

}  // namespace acrl
