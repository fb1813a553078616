#include "engine/fe/fe_workspace.h"

namespace spine::engine {

FeWorkspace::FeWorkspace(const FeModel& model)
    : K(model.pattern), fint(Eigen::VectorXd::Zero(model.dofCount())),
      fext(Eigen::VectorXd::Zero(model.dofCount())),
      fintElements(Eigen::VectorXd::Zero(model.dofCount())),
      rhs(Eigen::VectorXd::Zero(model.freeDofCount())),
      delta(Eigen::VectorXd::Zero(model.freeDofCount())),
      stepDelta(Eigen::VectorXd::Zero(model.freeDofCount())),
      residual6n(Eigen::VectorXd::Zero(model.dofCount())),
      delta6n(Eigen::VectorXd::Zero(model.dofCount())),
      step6n(Eigen::VectorXd::Zero(model.dofCount())),
      work6n(Eigen::VectorXd::Zero(model.dofCount())),
      work6n2(Eigen::VectorXd::Zero(model.dofCount())),
      fintPrev(Eigen::VectorXd::Zero(model.dofCount())),
      forcePrev(Eigen::VectorXd::Zero(model.dofCount())),
      forceNew(Eigen::VectorXd::Zero(model.dofCount())),
      dampNew(Eigen::VectorXd::Zero(model.dofCount())),
      gyro6n(Eigen::VectorXd::Zero(model.dofCount())),
      dampGyro6n(Eigen::VectorXd::Zero(model.dofCount())), backup(FeState::initial(model)),
      trial(FeState::initial(model)) {
    K.makeCompressed();
    blockSolver.allocate(model.blocks, model.nonSymmetricTangent);
    lastEvaluation.u = backup.u;
    lastEvaluation.x = backup.x;
    lastEvaluation.R = backup.R;
    lastEvaluation.loads = static_cast<const FeLoadInputs&>(backup);
}

} // namespace spine::engine
