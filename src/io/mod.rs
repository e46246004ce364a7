//! Readers and writers: cdd `.ext`/`.ine`, OFF, JSON; exact number syntax.
