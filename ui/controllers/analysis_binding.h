// AnalysisBinding: keeps the analysis views (timeline, graph, plots, inspector) in step with the
// Document, in both directions. Views never see the document: the binding converts results with
// core_adapters.h and answers view signals with document edits (frame, selection, settings), so
// the main window only creates the views, docks them and creates one binding.
#pragma once

#include <QObject>

namespace choros::ui {

class Document;
class GraphView;
class Inspector;
class PlotsView;
class TimelineView;

class AnalysisBinding : public QObject {
  Q_OBJECT

 public:
  // Any view may be null (then it is skipped). The views and the document must outlive `this`.
  AnalysisBinding(Document* document, TimelineView* timeline, GraphView* graph, PlotsView* plots,
                  Inspector* inspector, QObject* parent = nullptr);

 private:
  void refreshResult();
  void refreshTimeline();
  void refreshSpectrum();
  void refreshStitchingPlot();
  void refreshFrame(int frame);
  void refreshSelection(int pattern);
  [[nodiscard]] double takeFrameRate() const;

  Document* document_;
  TimelineView* timeline_;
  GraphView* graph_;
  PlotsView* plots_;
  Inspector* inspector_;
  bool stitching_plot_stale_ = true;  // the "before" curve is re-assembled only when shown
};

}  // namespace choros::ui
