// Placeholder so a layer without sources still forms a library target.
