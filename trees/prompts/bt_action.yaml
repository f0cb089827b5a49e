# yaml-language-server: $schema=../../schemas/prompts.schema.json
#
# Prompts of the BT-ACTION tree (trees/bt_action.yaml). Written for small local models:
#  - the system message is static (persona + catalogue) so llama.cpp reuses its KV cache across the
#    several checks of one turn;
#  - each yes/no prompt asks ONE narrow question and asks for "yes" or "no" as the first word (the engine
#    scores P(yes) from the next token); the letter prompt asks for one letter;
#  - the instructions name no domain: the domain comes in through `domain.*`.
# Few-shot examples are plain text (not templates), so they cannot read the catalogue. They refer to known
# tasks by their place in the list ("number 2 on your list") or carry their own small, made-up task where
# the prompt shows one (mapping, task_options). Domain-specific examples belong in the domain files.

system: |-
  You are {{ domain.persona.name }}, {{ domain.persona.role }}.
  In each conversation, "Robot" is you and "User" is the person you help. The user speaks to you, so their words come through speech recognition and can contain misheard words.
  You can do only the known tasks listed below, changed versions of them, or new combinations of their steps, using only the actions and items listed below. Nothing else is available to you. One step can use at most {{ domain.limits.max_quantity }} of anything, and a plan has at most {{ domain.limits.max_steps }} steps.

  {{ domain.catalogue }}

prompts:
  # -- the user's answer to a proposed plan ---------------------------------------------------------
  user_agrees:
    description: Did the user's latest message accept the plan the robot just proposed?
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: In the conversation above, the robot proposed a plan. Does the user's latest message accept that plan as it is? Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: This is a new set of steps: I will do number 3 on my list, but twice. Does that sound good?
          User: Yes, go ahead.

          Latest user message: "Yes, go ahead."
          Question: In the conversation above, the robot proposed a plan. Does the user's latest message accept that plan as it is? Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: This is a new set of steps: I will do number 1 on my list without its last step. Does that sound good?
          User: No, I changed my mind.

          Latest user message: "No, I changed my mind."
          Question: In the conversation above, the robot proposed a plan. Does the user's latest message accept that plan as it is? Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: This is a new set of steps: I will do number 2 on my list and then number 5. Does that sound good?
          User: Hmm, actually just do number 4 instead.

          Latest user message: "Hmm, actually just do number 4 instead."
          Question: In the conversation above, the robot proposed a plan. Does the user's latest message accept that plan as it is? Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: This is a new set of steps: I will do number 6 on my list with one extra item. Does that sound good?
          User: Perfect, thank you.

          Latest user message: "Perfect, thank you."
          Question: In the conversation above, the robot proposed a plan. Does the user's latest message accept that plan as it is? Answer with one word: yes or no.
        answer: "yes"

  # -- Ambiguous ----------------------------------------------------------------------------------------
  ambiguity:
    description: >-
      Is the latest request vague, a request for suggestions, or garbled speech, so that the robot should ask
      a follow-up question? (No when the conversation shows the user has already made a choice.)
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: Is the user's latest message unclear about what they want - vague, asking for a suggestion, or garbled - so that the robot must ask before acting? If the user has just picked one of the things the robot offered, the answer is no. Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: What do you recommend?

          Latest user message: "What do you recommend?"
          Question: Is the user's latest message unclear about what they want - vague, asking for a suggestion, or garbled - so that the robot must ask before acting? If the user has just picked one of the things the robot offered, the answer is no. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: I'd like number 3 on your list, please.

          Latest user message: "I'd like number 3 on your list, please."
          Question: Is the user's latest message unclear about what they want - vague, asking for a suggestion, or garbled - so that the robot must ask before acting? If the user has just picked one of the things the robot offered, the answer is no. Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Purple under the, um, seven Tuesday please.

          Latest user message: "Purple under the, um, seven Tuesday please."
          Question: Is the user's latest message unclear about what they want - vague, asking for a suggestion, or garbled - so that the robot must ask before acting? If the user has just picked one of the things the robot offered, the answer is no. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: What can you do?
          Robot: I could do number 1, number 4 or number 7 on my list. Which would you like?
          User: The second one you said.

          Latest user message: "The second one you said."
          Question: Is the user's latest message unclear about what they want - vague, asking for a suggestion, or garbled - so that the robot must ask before acting? If the user has just picked one of the things the robot offered, the answer is no. Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Do number 2 on your list, but twice.

          Latest user message: "Do number 2 on your list, but twice."
          Question: Is the user's latest message unclear about what they want - vague, asking for a suggestion, or garbled - so that the robot must ask before acting? If the user has just picked one of the things the robot offered, the answer is no. Answer with one word: yes or no.
        answer: "no"

  follow_up:
    description: A short follow-up question that offers up to 3 known tasks by title.
    answer: text
    user: |-
      Conversation so far:
      {{ history }}

      The user's latest message does not yet say clearly what they want. Write your next reply to the user:
      - If the words look misheard, name the known task they most likely mean and ask "Did you mean the ...?".
      - If they ask for something that is not a known task, say sorry that you cannot do it and suggest up to 3 similar known tasks.
      - If they ask what you recommend, recommend one or two known tasks.
      - Otherwise, suggest up to 3 known tasks that fit what they said, or ask for the detail you need.
      Name known tasks only by their exact titles from the list, and never offer anything that is not a known task. Use one to three short sentences, end with a question, and write only the words you will say.

  # -- Clear ----------------------------------------------------------------------------------------------
  known_task:
    description: >-
      Does the conversation ask for exactly one known task as it is? (Rewordings and references such as
      "option 2" count; changed versions and vague requests do not.)
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: Does the user ask for exactly one of the known tasks, as it is listed? Other words for the same task and references such as "option 2" count as yes; a changed version (something added, removed, swapped or doubled), several tasks, a vague wish or anything not on the list count as no. Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 2 on your list, please.

          Latest user message: "Number 2 on your list, please."
          Question: Does the user ask for exactly one of the known tasks, as it is listed? Other words for the same task and references such as "option 2" count as yes; a changed version (something added, removed, swapped or doubled), several tasks, a vague wish or anything not on the list count as no. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 4 on your list, but leave out its last item.

          Latest user message: "Number 4 on your list, but leave out its last item."
          Question: Does the user ask for exactly one of the known tasks, as it is listed? Other words for the same task and references such as "option 2" count as yes; a changed version (something added, removed, swapped or doubled), several tasks, a vague wish or anything not on the list count as no. Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Surprise me.
          Robot: I could do number 1, number 5 or number 8 on my list. Which one would you like?
          User: Option 2 sounds good.

          Latest user message: "Option 2 sounds good."
          Question: Does the user ask for exactly one of the known tasks, as it is listed? Other words for the same task and references such as "option 2" count as yes; a changed version (something added, removed, swapped or doubled), several tasks, a vague wish or anything not on the list count as no. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Just do something nice for me.

          Latest user message: "Just do something nice for me."
          Question: Does the user ask for exactly one of the known tasks, as it is listed? Other words for the same task and references such as "option 2" count as yes; a changed version (something added, removed, swapped or doubled), several tasks, a vague wish or anything not on the list count as no. Answer with one word: yes or no.
        answer: "no"

  task_options:
    description: "KNOWNO scoring: which option (by letter) does the user's latest request mean?"
    answer: letter
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Options:
      {% for option in options %}
      {{ option.letter }}) {{ option.title }}
      {% endfor %}
      Question: Which option does the user's latest request mean? Answer with one letter only.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Could you water the plants for me?

          Latest user message: "Could you water the plants for me?"
          Options:
          A) Fold the laundry
          B) Water the plants
          C) Take out the rubbish
          D) none of these
          Question: Which option does the user's latest request mean? Answer with one letter only.
        answer: B
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Can you wash my car?
          Robot: Sorry, I can't wash cars. I could take out the rubbish, fold the laundry or water the plants. Which would you like?
          User: The first one, please.

          Latest user message: "The first one, please."
          Options:
          A) Water the plants
          B) Take out the rubbish
          C) Fold the laundry
          D) none of these
          Question: Which option does the user's latest request mean? Answer with one letter only.
        answer: B
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Please feed the cat.

          Latest user message: "Please feed the cat."
          Options:
          A) Take out the rubbish
          B) Fold the laundry
          C) Water the plants
          D) none of these
          Question: Which option does the user's latest request mean? Answer with one letter only.
        answer: D

  mapping:
    description: Does the user want exactly this known task, unmodified (not doubled, nothing removed or added)?
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Task: {{ task.title }}{{ (" (" ~ task.description ~ ")") if task.description is defined and task.description else "" }}
      Question: Does the user want exactly this task, unchanged - not doubled, with nothing removed, added or swapped? Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Can you water the plants?

          Latest user message: "Can you water the plants?"
          Task: Water the plants (water every plant in the house once)
          Question: Does the user want exactly this task, unchanged - not doubled, with nothing removed, added or swapped? Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Water the plants, but skip the ones in the bedroom.

          Latest user message: "Water the plants, but skip the ones in the bedroom."
          Task: Water the plants (water every plant in the house once)
          Question: Does the user want exactly this task, unchanged - not doubled, with nothing removed, added or swapped? Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: What can you do?
          Robot: I could fold the laundry or water the plants. Which would you like?
          User: Option 2 sounds good.

          Latest user message: "Option 2 sounds good."
          Task: Water the plants (water every plant in the house once)
          Question: Does the user want exactly this task, unchanged - not doubled, with nothing removed, added or swapped? Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Fold the laundry, and do twice as much as usual.

          Latest user message: "Fold the laundry, and do twice as much as usual."
          Task: Fold the laundry (fold one basket of clean laundry)
          Question: Does the user want exactly this task, unchanged - not doubled, with nothing removed, added or swapped? Answer with one word: yes or no.
        answer: "no"

  # -- Modification / Infeasible --------------------------------------------------------------------------
  capability:
    description: >-
      Can the robot do this with its known tasks, actions and items? (Changed versions, combinations and parts
      of known tasks count.)
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: Could the robot do what the user asks with its known tasks, actions and items? A known task, a changed version of one, a combination of them or a part of one counts as yes; a kind of task that none of the actions can do counts as no. Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 3 on your list, but twice as much.

          Latest user message: "Number 3 on your list, but twice as much."
          Question: Could the robot do what the user asks with its known tasks, actions and items? A known task, a changed version of one, a combination of them or a part of one counts as yes; a kind of task that none of the actions can do counts as no. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Please paint the walls blue.

          Latest user message: "Please paint the walls blue."
          Question: Could the robot do what the user asks with its known tasks, actions and items? A known task, a changed version of one, a combination of them or a part of one counts as yes; a kind of task that none of the actions can do counts as no. Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Can you do number 1 and number 2 on your list together?

          Latest user message: "Can you do number 1 and number 2 on your list together?"
          Question: Could the robot do what the user asks with its known tasks, actions and items? A known task, a changed version of one, a combination of them or a part of one counts as yes; a kind of task that none of the actions can do counts as no. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Fix the engine of my car, please.

          Latest user message: "Fix the engine of my car, please."
          Question: Could the robot do what the user asks with its known tasks, actions and items? A known task, a changed version of one, a combination of them or a part of one counts as yes; a kind of task that none of the actions can do counts as no. Answer with one word: yes or no.
        answer: "no"

  physical_request:
    description: Is the user asking the robot to physically do something (not asking a question or chatting)?
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: Is the user asking the robot to physically do or make something, rather than asking a question or chatting? Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Do number 2 on your list, but with one more item.

          Latest user message: "Do number 2 on your list, but with one more item."
          Question: Is the user asking the robot to physically do or make something, rather than asking a question or chatting? Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Can you tell me how number 4 on your list is done?

          Latest user message: "Can you tell me how number 4 on your list is done?"
          Question: Is the user asking the robot to physically do or make something, rather than asking a question or chatting? Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: What's the weather going to be like tomorrow?

          Latest user message: "What's the weather going to be like tomorrow?"
          Question: Is the user asking the robot to physically do or make something, rather than asking a question or chatting? Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Please do number 1 on your list for me.

          Latest user message: "Please do number 1 on your list for me."
          Question: Is the user asking the robot to physically do or make something, rather than asking a question or chatting? Answer with one word: yes or no.
        answer: "yes"

  needs_new_plan:
    description: Does this need a new sequence of steps, i.e. is it NOT one known task unmodified?
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: Does the robot need a new sequence of steps for this? Answer no only if the user wants exactly one known task with nothing changed; answer yes if anything is added, removed, swapped, doubled or combined. Answer with one word: yes or no.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 2 on your list, please.

          Latest user message: "Number 2 on your list, please."
          Question: Does the robot need a new sequence of steps for this? Answer no only if the user wants exactly one known task with nothing changed; answer yes if anything is added, removed, swapped, doubled or combined. Answer with one word: yes or no.
        answer: "no"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 2 on your list, but do it twice.

          Latest user message: "Number 2 on your list, but do it twice."
          Question: Does the robot need a new sequence of steps for this? Answer no only if the user wants exactly one known task with nothing changed; answer yes if anything is added, removed, swapped, doubled or combined. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: I'd like number 5 on your list without its last item.

          Latest user message: "I'd like number 5 on your list without its last item."
          Question: Does the robot need a new sequence of steps for this? Answer no only if the user wants exactly one known task with nothing changed; answer yes if anything is added, removed, swapped, doubled or combined. Answer with one word: yes or no.
        answer: "yes"
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: What can you do?
          Robot: I could do number 3, number 6 or number 9 on my list. Which one would you like?
          User: The last one you said.

          Latest user message: "The last one you said."
          Question: Does the robot need a new sequence of steps for this? Answer no only if the user wants exactly one known task with nothing changed; answer yes if anything is added, removed, swapped, doubled or combined. Answer with one word: yes or no.
        answer: "no"

  feasibility:
    description: >-
      Can it be made from the available items only, in reasonable quantities? Answers yes/no and, in the same
      call, a one-sentence reason.
    answer: yes_no
    user: |-
      Conversation so far:
      {{ history }}

      Latest user message: "{{ user_input }}"
      Question: Can the robot do what the user asks using only the items in its list, in reasonable amounts? If it needs an item that is not in the list, or far too much of something, the answer is no. Answer yes or no, then give a one-sentence reason.
    examples:
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 3 on your list, but with a diamond ring added.

          Latest user message: "Number 3 on your list, but with a diamond ring added."
          Question: Can the robot do what the user asks using only the items in its list, in reasonable amounts? If it needs an item that is not in the list, or far too much of something, the answer is no. Answer yes or no, then give a one-sentence reason.
        answer: no. There is no diamond ring among my items.
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 1 on your list, but twice.

          Latest user message: "Number 1 on your list, but twice."
          Question: Can the robot do what the user asks using only the items in its list, in reasonable amounts? If it needs an item that is not in the list, or far too much of something, the answer is no. Answer yes or no, then give a one-sentence reason.
        answer: yes. Everything needed is available.
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 2 on your list, five hundred times over.

          Latest user message: "Number 2 on your list, five hundred times over."
          Question: Can the robot do what the user asks using only the items in its list, in reasonable amounts? If it needs an item that is not in the list, or far too much of something, the answer is no. Answer yes or no, then give a one-sentence reason.
        answer: no. Five hundred times is far more than I can reasonably do.
      - user: |-
          Conversation so far:
          Robot: Hello! How can I help you today?
          User: Number 4 on your list, but leave out its first item.

          Latest user message: "Number 4 on your list, but leave out its first item."
          Question: Can the robot do what the user asks using only the items in its list, in reasonable amounts? If it needs an item that is not in the list, or far too much of something, the answer is no. Answer yes or no, then give a one-sentence reason.
        answer: yes. Everything needed is available.

  # -- replies that end a turn --------------------------------------------------------------------------
  out_of_scope:
    description: Decline politely; the request is outside the robot's capabilities.
    answer: text
    user: |-
      Conversation so far:
      {{ history }}

      The user's latest request is outside what you can do. Write your reply to the user: say sorry, say briefly that this is outside your capabilities, and invite them to ask for something you can do (you may name one or two known tasks by their exact titles). Use one or two short sentences and write only the words you will say.

  fallback:
    description: The request is unclear or not a task; ask briefly what the user would like.
    answer: text
    user: |-
      Conversation so far:
      {{ history }}

      You could not tell what the user wants you to do, or their latest message is not a request for a task. Write your reply to the user: respond briefly and kindly to what they said, then ask what they would like you to do. Do not promise anything that is not in your list. Use one or two short sentences and write only the words you will say.

  # -- new plans ------------------------------------------------------------------------------------------
  generate_plan:
    description: Write a new sequence of steps for the request from the catalogue's actions and items, as JSON.
    answer: json
    user: |-
      Steps of the known tasks:
      {% for t in domain.closest %}
      - {{ t.title }}: {{ t.steps | join("; ") }}
      {% endfor %}

      Conversation so far:
      {{ history }}

      Write a new sequence of steps that does what the user asks in the conversation.
      - Start from the steps of the known task closest to the request and change only what the user asked for.
      - Use only the actions and items in your list, spelled exactly as listed, with the right number of arguments.
      - Use at most {{ domain.limits.max_steps }} steps, and at most {{ domain.limits.max_quantity }} of anything in one step.
      {% if domain.end_with is defined and domain.end_with %}
      - The last step must be one of these actions: {{ domain.end_with | join(", ") }}.
      {% endif %}
      - Number the steps "1", "2", "3" and so on, as strings.
      {% if errors is defined and errors %}

      Your previous attempt had these problems. Fix every one of them:
      {% for error in errors %}
      - {{ error }}
      {% endfor %}
      {% endif %}

      Answer with JSON only, in this form:
      {"sequence": [{"step": "1", "action": "action_name(argument, ...)"}, {"step": "2", "action": "..."}]}

  explain_plan:
    description: Explain a new plan in 2-4 short spoken sentences and ask whether it sounds good.
    answer: text
    user: |-
      Conversation so far:
      {{ history }}

      The new sequence of steps:
      {% for s in plan.sequence %}
      {{ s.step }}. {{ s.action }}
      {% endfor %}

      Explain to the user what you will do, in 2 to 4 short sentences that are easy to say aloud. Start by saying that this is a new set of steps, describe the steps in plain words (no function names, brackets or step numbers), and end by asking whether that sounds good. Write only the words you will say.

  # -- bt_action_plus: the LLM only names the edit; the planner writes the steps -------------------------
  extract_edit:
    description: >-
      Which known task does the user want changed, and how (items removed, added, swapped, scaled)? JSON,
      constrained to the domain's task ids and item names; the planner turns it into steps.
    answer: json
    user: |-
      Known tasks (id: what it uses):
      {% for t in domain.closest %}
      - {{ t.id }}: {{ t.steps | join("; ") }}
      {% endfor %}

      Conversation so far:
      {{ history }}

      The user wants one of the known tasks changed. Write the change as JSON:
      - "base_task": the id of the known task to start from;
      - "remove": items to leave out; "add": items to add;
      - "swap": [{"old": item, "new": item}] for an item used instead of another;
      - "scale": {item: factor} to make more or less of an item (2 = double, 0.5 = half; "*" for everything);
      - "set": {item: count} for an exact number of an item.
      Leave out the fields the user did not ask for. Use only ids and item names from your list.

      Answer with JSON only, for example:
      {"base_task": "some_task_id", "remove": ["some_item"], "scale": {"other_item": 2}}
