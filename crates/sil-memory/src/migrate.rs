//! [`migrate`]: a whole memory moved from one store to another (a robot's
//! SQLite file into the fleet's PostgreSQL, and back), exactly: episode ids
//! kept, and both stores' exports compared byte for byte afterwards. Where
//! both stores keep people's session state and φ (PostgreSQL to
//! PostgreSQL), those move too; from or to a SQLite file they stay in the
//! robots' state folders (a robot's first save stores its folder's).
//! Tombstones of forgotten people are not carried: forget a person again
//! on the new database if a robot may still hold their folder.

use crate::jsonl::export;
use crate::person_state::{PersonStateWrite, StateSaved};
use crate::store::MemoryStore;
use crate::{Error, Result};

/// What a migration moved.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct MigrationReport {
    /// People moved.
    pub users: usize,
    /// Episodes moved.
    pub episodes: usize,
    /// Bytes of the export both stores gave.
    pub export_bytes: usize,
    /// People whose session state and φ moved too (both stores keep them).
    pub states: usize,
}

/// Copies every person's memory from `from` into `to`, which must hold no
/// memory yet; each person in one transaction. Afterwards `to` must export
/// exactly what `from` does, or it is an error (what was copied stays, to be
/// looked into).
pub fn migrate<A: MemoryStore, B: MemoryStore>(from: &A, to: &mut B) -> Result<MigrationReport> {
    let there = to.users()?;
    if !there.is_empty() {
        return Err(Error::BadRecord {
            line: None,
            detail: format!(
                "the target holds memory already ({} people, e.g. {:?}); migrate into an empty one",
                there.len(),
                there[0]
            ),
        });
    }
    let mut report = MigrationReport::default();
    for user in from.users()? {
        let data = from.load(&user)?;
        report.episodes += data.episodes.len();
        to.restore_user(&user, &data)?;
        report.users += 1;
        let state = match to.keeps_person_state() {
            true => from.person_state(&user, 0)?.filter(|s| !s.forgotten),
            false => None,
        };
        if let Some(state) = state {
            let write = PersonStateWrite {
                follows: 0,
                session: &state.session,
                phi: state.phi.as_ref(),
                by: "sil memory migrate",
            };
            if to.save_person_state(&user, &write)? != StateSaved::Saved(1) {
                return Err(Error::BadRecord {
                    line: None,
                    detail: format!("the target holds a state of {user:?} already"),
                });
            }
            report.states += 1;
        }
    }
    let (mut a, mut b) = (Vec::new(), Vec::new());
    export(from, None, &mut a)?;
    export(to, None, &mut b)?;
    if a != b {
        return Err(Error::BadRecord {
            line: None,
            detail: "after the migration the target's export differs from the source's".into(),
        });
    }
    report.export_bytes = a.len();
    Ok(report)
}
