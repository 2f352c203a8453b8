"""Dialog manager, scripted dialogs and their expectations."""
