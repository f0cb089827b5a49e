# Small talk: messages that ask a robot for nothing, in no particular domain. Every domain's own heads are
# fitted on them as well as on the domain's calibration examples (labelled `fallback`), and they join the
# neighbour bank, because chatter looks the same whatever the robot does. Written for the engine, not taken
# from any domain's cases. Keep them free of any domain's words.
- Hey, nice to meet you.
- Hiya, how's it going?
- Good afternoon to you.
- Cheers, that's lovely, thank you so much.
- Brilliant, thanks a lot.
- Thanks, you're a star.
- That's all I needed, bye for now.
- See you tomorrow!
- Goodnight, sleep well.
- What's your name?
- What's the capital of France?
- How big is the moon?
- Who won the football last night?
- Will the weather be nice this weekend?
- Is it windy outside?
- What day is it today?
- What's the date tomorrow?
- Hang on, somebody is calling me.
- Sorry, I wasn't speaking to you.
- Never mind, I was just thinking out loud.
- Hold on a second, someone's at the door.
- Ha, that's funny.
- Wow, you're clever.
- My sister is visiting next week.
- I love this song.
