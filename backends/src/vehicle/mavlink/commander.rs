//! Arming and mode orders to ArduSub, carried out by a task of their own: each goes out as a
//! COMMAND_LONG and waits for its acknowledgement (three tries of `ack_timeout_s`), so the
//! vehicle actor, which hands the order over and goes on, never waits for the vehicle. What
//! became of each order lands in a shared [`Intent`]: what was accepted (to tell the
//! autopilot's own decisions from ours), and what was refused or went unanswered (for the
//! status to say).

use std::time::Duration;

use aquachat_runtime::Clock;
use aquachat_runtime::backend::Latest;
use mavlink::dialects::ardupilotmega::{
    COMMAND_ACK_DATA, COMMAND_LONG_DATA, MavCmd, MavMessage, MavResult,
};
use tokio::sync::{broadcast, mpsc, oneshot};

use super::ardusub;
use super::state::{Heard, Intent, Refusal, Wanted};

/// Tries of each command before it counts as unanswered.
const TRIES: u32 = 3;
/// How recent a STATUSTEXT must be to explain a refusal, s.
const WARNING_EXPLAINS_S: f64 = 2.0;

/// What the backend asks of ArduSub.
#[derive(Debug)]
pub enum Order {
    /// Arm or disarm; with a mode, that mode first, as a pilot would (and not armed if it
    /// is refused).
    Arm { armed: bool, mode: Option<u32> },
    /// Change mode.
    Mode(u32),
    /// Answered once every order before it is done.
    Flush(oneshot::Sender<()>),
}

/// The task's half.
pub struct Commander {
    pub clock: Clock,
    pub out: mpsc::Sender<MavMessage>,
    pub acks: broadcast::Sender<COMMAND_ACK_DATA>,
    pub orders: mpsc::Receiver<Order>,
    pub heard: Latest<Heard>,
    pub intent: Latest<Intent>,
    pub target: (u8, u8),
    pub ack_timeout_s: f64,
}

/// What one command came to.
enum Answer {
    Accepted,
    Refused(MavResult),
    Unanswered,
    /// The link task is gone: the backend is shutting down.
    Gone,
}

impl Commander {
    /// Carries out orders one after the other until the backend goes.
    pub async fn run(mut self) {
        while let Some(order) = self.orders.recv().await {
            match order {
                Order::Flush(done) => {
                    let _ = done.send(());
                }
                Order::Mode(number) => {
                    self.mode(number).await;
                }
                Order::Arm { armed, mode } => {
                    if let Some(number) = mode
                        && !self.mode(number).await
                    {
                        tracing::warn!("not arming: the mode was not set");
                        continue;
                    }
                    self.arm(armed).await;
                }
            }
        }
    }

    /// Sets the mode; true once ArduSub has accepted it.
    async fn mode(&mut self, number: u32) -> bool {
        let name = ardusub::mode_name(number);
        let answer = self
            .command(
                MavCmd::MAV_CMD_DO_SET_MODE,
                [1.0, number as f32, 0.0, 0.0, 0.0, 0.0, 0.0],
            )
            .await;
        let accepted = matches!(answer, Answer::Accepted);
        let now = self.clock.now_s();
        if accepted {
            self.intent.edit(|i| {
                i.mode = Some((number, now));
                i.refused = None;
            });
        } else {
            self.refused(&answer, &format!("change to {name}"), Wanted::Mode(number));
        }
        accepted
    }

    async fn arm(&mut self, armed: bool) {
        let what = if armed { "arm" } else { "disarm" };
        let answer = self
            .command(
                MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
                [f32::from(u8::from(armed)), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            )
            .await;
        let now = self.clock.now_s();
        if matches!(answer, Answer::Accepted) {
            self.intent.edit(|i| {
                i.armed = Some((armed, now));
                i.refused = None;
            });
        } else {
            self.refused(&answer, what, Wanted::Armed(armed));
        }
    }

    /// Records and logs an order not carried out.
    fn refused(&self, answer: &Answer, what: &str, wanted: Wanted) {
        let said = match answer {
            Answer::Accepted => return,
            Answer::Refused(result) => format!(
                "ArduSub refused to {what}: {}{}",
                result_words(*result),
                self.last_warning()
            ),
            Answer::Unanswered => format!(
                "ArduSub did not answer the order to {what} ({TRIES} tries, {:.1} s each)",
                self.ack_timeout_s
            ),
            Answer::Gone => return,
        };
        tracing::warn!("{said}");
        self.intent
            .edit(|i| i.refused = Some(Refusal { said, wanted }));
    }

    /// The autopilot's latest warning (a failed pre-arm check), to explain a refusal.
    fn last_warning(&self) -> String {
        let (heard, _) = self.heard.read();
        let now = self.clock.now_s();
        heard
            .warnings
            .iter()
            .rev()
            .find(|(_, at)| now - at <= WARNING_EXPLAINS_S)
            .map(|(t, _)| format!(" ({t})"))
            .unwrap_or_default()
    }

    /// Sends a command and waits for its acknowledgement, trying [`TRIES`] times.
    async fn command(&self, command: MavCmd, params: [f32; 7]) -> Answer {
        let (target_system, target_component) = self.target;
        for _ in 0..TRIES {
            let mut acks = self.acks.subscribe();
            let msg = MavMessage::COMMAND_LONG(COMMAND_LONG_DATA {
                param1: params[0],
                param2: params[1],
                param3: params[2],
                param4: params[3],
                param5: params[4],
                param6: params[5],
                param7: params[6],
                command,
                target_system,
                target_component,
                confirmation: 0,
            });
            if self.out.send(msg).await.is_err() {
                return Answer::Gone;
            }
            let wait = self
                .clock
                .sleep(Duration::from_secs_f64(self.ack_timeout_s));
            tokio::pin!(wait);
            loop {
                tokio::select! {
                    _ = &mut wait => break,
                    ack = acks.recv() => match ack {
                        Ok(a) if a.command == command => match a.result {
                            MavResult::MAV_RESULT_ACCEPTED => return Answer::Accepted,
                            // Still working on it: keep waiting.
                            MavResult::MAV_RESULT_IN_PROGRESS => {}
                            other => return Answer::Refused(other),
                        },
                        Ok(_) | Err(broadcast::error::RecvError::Lagged(_)) => {}
                        Err(broadcast::error::RecvError::Closed) => return Answer::Gone,
                    },
                }
            }
        }
        Answer::Unanswered
    }
}

/// A command's result in words.
fn result_words(result: MavResult) -> &'static str {
    match result {
        MavResult::MAV_RESULT_TEMPORARILY_REJECTED => "not now",
        MavResult::MAV_RESULT_DENIED => "denied",
        MavResult::MAV_RESULT_UNSUPPORTED => "not supported",
        MavResult::MAV_RESULT_FAILED => "failed",
        MavResult::MAV_RESULT_CANCELLED => "cancelled",
        _ => "not done",
    }
}
