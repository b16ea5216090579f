//! [`AnyStore`]: any [`MemoryStore`] behind one type, so the agent is not
//! generic over where its memory lives (SQLite on disk, or in memory).

use sil_memory::{
    Committed, MemoryStore, PersonState, PersonStateWrite, Result, StateSaved, TurnWrite, UserData,
};

/// A boxed memory store.
pub struct AnyStore(pub Box<dyn MemoryStore + Send>);

impl std::fmt::Debug for AnyStore {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("AnyStore")
    }
}

impl MemoryStore for AnyStore {
    fn load(&self, user: &str) -> Result<UserData> {
        self.0.load(user)
    }
    fn commit(&mut self, user: &str, turn: &TurnWrite) -> Result<Committed> {
        self.0.commit(user, turn)
    }
    fn revision(&self, user: &str) -> Result<Option<i64>> {
        self.0.revision(user)
    }
    fn load_since(
        &self,
        user: &str,
        held: Option<(i64, &UserData)>,
    ) -> Result<(Option<i64>, UserData)> {
        self.0.load_since(user, held)
    }
    fn users(&self) -> Result<Vec<String>> {
        self.0.users()
    }
    fn delete_user(&mut self, user: &str) -> Result<()> {
        self.0.delete_user(user)
    }
    fn import_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        self.0.import_user(user, data)
    }
    fn restore_user(&mut self, user: &str, data: &UserData) -> Result<()> {
        self.0.restore_user(user, data)
    }
    fn keeps_person_state(&self) -> bool {
        self.0.keeps_person_state()
    }
    fn person_state(&self, user: &str, newer_than: i64) -> Result<Option<PersonState>> {
        self.0.person_state(user, newer_than)
    }
    fn save_person_state(
        &mut self,
        user: &str,
        write: &PersonStateWrite<'_>,
    ) -> Result<StateSaved> {
        self.0.save_person_state(user, write)
    }
}
