//! One shape for the main area's tabs: each is a [`Tab`] that draws from
//! the window's shared [`TabContext`] (the case being edited, the runs,
//! the documentation of the keys, the waker of its jobs) and asks the
//! window for what only the window does through [`Action`]s, which the
//! window applies in one place after the frame's widgets
//! (`OffcraneApp::apply`).

use egui::Ui;

use crate::docs::KeyDocs;
use crate::forms::Editor;
use crate::jobs::Waker;
use crate::runs::Runs;

/// What a tab asks of the window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Save the case to its file (as File > Save).
    SaveCase,
}

/// What a tab draws from: the window's state that the tabs share.
pub struct TabContext<'a> {
    /// The case being edited, if one is open (its edits are validated by
    /// the library as any edit).
    pub editor: Option<&'a mut Editor>,
    /// The runs of the session.
    pub runs: &'a mut Runs,
    /// The documentation of the case keys (tooltips).
    pub docs: &'a KeyDocs,
    /// Wakes the window from the tab's worker threads.
    pub waker: &'a Waker,
    actions: Vec<Action>,
}

impl<'a> TabContext<'a> {
    /// The context of one frame.
    pub fn new(editor: Option<&'a mut Editor>, runs: &'a mut Runs, docs: &'a KeyDocs, waker: &'a Waker) -> Self {
        TabContext { editor, runs, docs, waker, actions: Vec::new() }
    }

    /// The case being edited, read only.
    pub fn editor(&self) -> Option<&Editor> {
        self.editor.as_deref()
    }

    /// Asks the window for `action` (applied after the frame's widgets).
    pub fn ask(&mut self, action: Action) {
        self.actions.push(action);
    }

    /// The actions asked for, in order.
    pub fn into_actions(self) -> Vec<Action> {
        self.actions
    }
}

/// A tab of the main area.
pub trait Tab {
    /// Its title in the row of tabs.
    fn title(&self) -> &'static str;

    /// Takes the results of its worker threads (every frame, shown or not).
    fn poll(&mut self) {}

    /// Whether one of its worker threads runs (the window then draws a
    /// frame ten times a second, so that its progress moves).
    fn busy(&self) -> bool {
        false
    }

    /// Draws it.
    fn ui(&mut self, ui: &mut Ui, cx: &mut TabContext<'_>);
}
