# Reader threads and the low-level writer: header-only templates.
