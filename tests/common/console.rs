//! `aquachat chat`, driven through its stdin as a person would type.

use std::io::{BufRead, BufReader, Write};
use std::process::{Child, ChildStdin, Stdio};
use std::sync::mpsc;
use std::time::{Duration, Instant};

pub struct Console {
    child: Child,
    stdin: ChildStdin,
    lines: mpsc::Receiver<String>,
    seen: Vec<String>,
}

impl Console {
    /// `aquachat chat <args>`, with these environment variables set.
    pub fn start(args: &[&str], env: &[(&str, &str)]) -> Self {
        let mut child = super::aquachat()
            .arg("chat")
            .args(args)
            .envs(env.iter().copied())
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        let stdin = child.stdin.take().unwrap();
        let stdout = child.stdout.take().unwrap();
        let (tx, lines) = mpsc::channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        Self {
            child,
            stdin,
            lines,
            seen: Vec::new(),
        }
    }

    pub fn say(&mut self, line: &str) {
        writeln!(self.stdin, "{line}").unwrap();
    }

    /// Waits for a line containing `text`; returns it.
    pub fn expect(&mut self, text: &str) -> String {
        let until = Instant::now() + super::PATIENCE;
        while Instant::now() < until {
            if let Ok(line) = self.lines.recv_timeout(Duration::from_millis(200)) {
                self.seen.push(line.clone());
                if line.contains(text) {
                    return line;
                }
            }
        }
        panic!("no line with {text:?}; seen:\n{}", self.seen.join("\n"));
    }

    /// True when no line seen so far contains `text`.
    pub fn never_saw(&self, text: &str) -> bool {
        !self.seen.iter().any(|l| l.contains(text))
    }

    pub fn quit(mut self) {
        self.say("quit");
        let status = self.child.wait().unwrap();
        assert!(status.success());
    }
}
