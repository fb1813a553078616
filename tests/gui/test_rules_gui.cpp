// One home for each rule: the same bad values typed into the workstation's tables and given to
// spinelab-cli are refused by the same engine rule (engine/cases/case_rules.h,
// engine/anatomy/anatomy_rules.h), and values on the bounds are accepted by both.
#include "app/cli/cli_command.h"
#include "app/spine_document.h"
#include "engine/anatomy/anatomy_rules.h"
#include "engine/anatomy/spec_json.h"
#include "engine/anatomy/template_data.h"
#include "engine/cases/case_rules.h"
#include "engine/cases/case_validation.h"
#include "engine/project/project.h"
#include "gui_test_window.h"
#include "widgets/case_panel.h"
#include "widgets/dimension_table.h"
#include "widgets/dimension_table_model.h"

#include <QFile>
#include <QTest>

#include <sstream>
#include <string>
#include <vector>

using spine::widgets::CasePanel;
using spine::widgets::ConstraintPreset;
using spine::widgets::DimensionTableModel;
using spine::widgets::LoadTableModel;

namespace {

struct CliResult {
    int rc = -1;
    std::string out, err;
};

CliResult runCli(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    CliResult r;
    r.rc = spine::app::cli::runCli(args, {out, err});
    r.out = out.str();
    r.err = err.str();
    return r;
}

} // namespace

class RulesGuiTest : public QObject, public spine::tests::MainWindowTest {
    Q_OBJECT
private slots:
    void initTestCase() { initMainWindowTests(); }
    void init() { openMainWindow(Wait::Exposed); }
    void cleanup() { closeMainWindow(); }

    void loadValuesAreJudgedAlikeByTableAndCli();
    void prescribedValuesAreJudgedAlikeByTableAndCli();
    void dimensionsAreJudgedAlikeByTableAndCustomise();

private:
    CasePanel* panel() const { return m_window->casePanel(); }
    spine::app::SpineDocument* doc() const { return m_window->document(); }
    /// spinelab-cli cases on the document's project saved to a file: its exit code and output.
    CliResult cliCases();
};

CliResult RulesGuiTest::cliCases() {
    const std::string path = m_tmp.filePath(QStringLiteral("rules.spinelab")).toStdString();
    spine::engine::saveProject(path, doc()->project());
    return runCli({"cases", path});
}

void RulesGuiTest::loadValuesAreJudgedAlikeByTableAndCli() {
    panel()->applyPreset(ConstraintPreset::PelvisFixed);
    panel()->addForce(QStringLiteral("T1"));
    LoadTableModel* model = panel()->loads();
    const int row = model->rowCount() - 1;
    const QModelIndex x = model->index(row, LoadTableModel::X);

    // Just over the bound: the table refuses it by the engine's rule ...
    const double over = spine::engine::kMaxLoadComponent * 1.5;
    QVERIFY(!model->setData(x, QString::number(over), Qt::EditRole));
    QVERIFY(model->lastRuleViolation().has_value());
    QCOMPARE(model->lastRuleViolation()->rule, spine::engine::CaseRule::LoadBeyondPhysiology);
    const std::string ruleText = model->lastRuleViolation()->message();

    // ... and the same value in the project's case is refused by spinelab-cli with the same rule.
    spine::engine::Project p = doc()->project();
    auto& c = p.cases.at(static_cast<std::size_t>(doc()->activeCase()));
    c.loads.at(static_cast<std::size_t>(row)).vector.x() = over;
    const std::vector<spine::engine::CaseProblem> problems = spine::engine::validateCase(c);
    QVERIFY(spine::engine::hasErrors(problems));
    const std::string path = m_tmp.filePath(QStringLiteral("over.spinelab")).toStdString();
    spine::engine::saveProject(path, p);
    const CliResult r = runCli({"cases", path});
    QVERIFY2(r.out.find(ruleText) != std::string::npos || r.err.find(ruleText) != std::string::npos,
             (r.out + r.err).c_str());

    // On the bound: both accept it.
    QVERIFY(model->setData(x, QString::number(spine::engine::kMaxLoadComponent), Qt::EditRole));
    QVERIFY(!model->lastRuleViolation().has_value());
    const CliResult ok = cliCases();
    QVERIFY2(ok.out.find("physiological") == std::string::npos &&
                 ok.err.find("physiological") == std::string::npos,
             (ok.out + ok.err).c_str());

    // A follower load must be a compression, in the table and in a case file alike.
    panel()->addFollowerLoad();
    const int f = model->rowCount() - 1;
    QVERIFY(!model->setData(model->index(f, LoadTableModel::X), QStringLiteral("0"), Qt::EditRole));
    QCOMPARE(model->lastRuleViolation()->rule, spine::engine::CaseRule::FollowerNotCompressive);
    const std::string caseText =
        R"({"format": "spinelab-case", "version": 1,
            "boundary_conditions": [{"preset": "pelvis_fixed"}],
            "loads": [{"type": "follower_load", "from": "T1", "to": "Sacrum", "force_N": 0}]})";
    const std::string casePath = m_tmp.filePath(QStringLiteral("follower.json")).toStdString();
    QVERIFY(spine::tests::writeFile(QString::fromStdString(casePath),
                                    QByteArray::fromStdString(caseText)));
    const CliResult solve = runCli({"solve", casePath, "-o", m_tmp.path().toStdString()});
    QCOMPARE(solve.rc, 2);
    QVERIFY2(solve.err.find(model->lastRuleViolation()->message()) != std::string::npos,
             solve.err.c_str());
}

void RulesGuiTest::prescribedValuesAreJudgedAlikeByTableAndCli() {
    panel()->applyPreset(ConstraintPreset::PelvisFixed);
    auto* bc = panel()->boundaryConditions();
    const int t1 = bc->rowOfLevel(QStringLiteral("T1"));
    QVERIFY(t1 >= 0);
    // 250 mm along X (column 0): more than the spine allows.
    QVERIFY(!bc->setData(bc->index(t1, 0), 250.0, Qt::EditRole));
    QVERIFY(bc->lastRuleViolation().has_value());
    QCOMPARE(bc->lastRuleViolation()->rule, spine::engine::CaseRule::DisplacementBeyondSpine);
    spine::engine::Project p = doc()->project();
    auto& c = p.cases.at(static_cast<std::size_t>(doc()->activeCase()));
    spine::engine::CaseConstraint k;
    k.level = "T1";
    k.fixed[0] = true;
    k.value[0] = 0.25;
    c.constraints.push_back(k);
    spine::engine::renumberCaseFields(c);
    const auto problems = spine::engine::validateCase(c);
    bool named = false;
    for (const auto& problem : problems)
        named =
            named || problem.message.find(bc->lastRuleViolation()->message()) != std::string::npos;
    QVERIFY2(named, spine::engine::formatProblems(problems).c_str());
    // 200 mm, the bound, is accepted by both.
    QVERIFY(bc->setData(bc->index(t1, 0), 200.0, Qt::EditRole));
    QVERIFY(!bc->lastRuleViolation().has_value());
    const spine::engine::Project edited = doc()->project();
    for (const auto& problem : spine::engine::validateCase(
             edited.cases.at(static_cast<std::size_t>(doc()->activeCase()))))
        QVERIFY2(problem.message.find("larger than the spine") == std::string::npos,
                 problem.message.c_str());
}

void RulesGuiTest::dimensionsAreJudgedAlikeByTableAndCustomise() {
    DimensionTableModel* model = m_window->dimensionTable()->model();
    const QModelIndex index =
        model->index(model->rowOf(QStringLiteral("L3")),
                     DimensionTableModel::columnOf(QStringLiteral("pedicle_width")));
    QVERIFY(index.isValid());
    const double high = index.data(DimensionTableModel::kRangeHighRole).toDouble();
    const double tooWide = high * 1.2; // mm
    QVERIFY(!model->setData(index, tooWide, Qt::EditRole));
    QVERIFY(model->lastViolation().has_value());
    QCOMPARE(model->lastViolation()->rule, spine::engine::DimensionRule::OutsideNormalRange);

    // The same value in a spine file given to customise: refused by the same rule, nothing
    // written.
    spine::engine::SpineSpec spec = spine::engine::defaultSpineSpec();
    const auto level = static_cast<std::size_t>(spec.indexOf("L3"));
    spec.levels[level].dims.pedicleWidth = tooWide * 1e-3;
    const std::string base = m_tmp.filePath(QStringLiteral("wide.json")).toStdString();
    spine::engine::saveSpecJson(base, spec);
    const std::string out = m_tmp.filePath(QStringLiteral("out.json")).toStdString();
    const CliResult r = runCli({"customise", "--base", base, "--output", out});
    QCOMPARE(r.rc, 1);
    QVERIFY2(r.err.find(model->lastViolation()->message()) != std::string::npos, r.err.c_str());
    QVERIFY(!QFile::exists(QString::fromStdString(out)));

    // The template values themselves pass both.
    const CliResult ok = runCli({"customise", "--output", out});
    QVERIFY2(ok.rc == 0, ok.err.c_str());
    QVERIFY(spine::engine::checkDimensions(spine::engine::loadSpecJson(out)).empty());
}

int main(int argc, char** argv) {
    return spine::tests::runGuiTests<RulesGuiTest>("spinelab_rules_tests", argc, argv);
}

#include "test_rules_gui.moc"
