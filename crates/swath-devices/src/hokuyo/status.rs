//! SCIP 2.0 status codes: the two characters after every echo.

/// A status code and what it means.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// `00`: done.
    Ok,
    /// `99`: a streamed scan follows (`MD`/`ME` data).
    Streaming,
    /// `0E`: the command is not defined.
    Undefined,
    /// `0G`: the `;string` is longer than 16 characters.
    StringTooLong,
    /// `0H`: the command is shorter than its parameters need.
    CommandTooShort,
    /// `0D`: the command is longer than its parameters allow.
    CommandTooLong,
    /// Any other code, e.g. `01`–`07` for bad scan parameters, `10` laser off.
    Code([u8; 2]),
}

impl Status {
    /// The two characters on the wire.
    pub fn code(&self) -> [u8; 2] {
        match *self {
            Status::Ok => *b"00",
            Status::Streaming => *b"99",
            Status::Undefined => *b"0E",
            Status::StringTooLong => *b"0G",
            Status::CommandTooShort => *b"0H",
            Status::CommandTooLong => *b"0D",
            Status::Code(c) => c,
        }
    }

    /// The status of two received characters.
    pub fn from_code(code: [u8; 2]) -> Self {
        match &code {
            b"00" => Status::Ok,
            b"99" => Status::Streaming,
            b"0E" => Status::Undefined,
            b"0G" => Status::StringTooLong,
            b"0H" => Status::CommandTooShort,
            b"0D" => Status::CommandTooLong,
            _ => Status::Code(code),
        }
    }

    /// What the code means for a scan request (`GD`/`GE`/`MD`/`ME`), as the SCIP 2.0
    /// specification lists them.
    pub fn meaning(&self) -> &'static str {
        match &self.code() {
            b"00" => "done",
            b"99" => "scan data follows",
            b"0E" => "command not defined",
            b"0G" => "string longer than 16 characters",
            b"0H" => "command too short",
            b"0D" => "command too long",
            b"01" => "starting step not a number",
            b"02" => "end step not a number",
            b"03" => "grouping not a number",
            b"04" => "end step out of range",
            b"05" => "end step before starting step",
            b"06" => "scan interval not a number",
            b"07" => "number of scans not a number",
            b"10" => "laser is off",
            b"0L" => "abnormal state",
            b"0M" => "unstable",
            _ => "not listed",
        }
    }
}
