"""The paper's 500-ride comfort and health study on the escooter FMU (tools/study)."""
