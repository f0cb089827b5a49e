# yaml-language-server: $schema=../schemas/tree.schema.json
#
# The paper's BT-ACTION tree (Leszczynski et al.), as data. Same decision structure as the reference
# implementation; the differences are deliberate:
#  - one tick per user message, from the root: `await_user` ends the turn (RUNNING) instead of re-ticking
#    recursively, so the reference's `var_known` gate is not needed;
#  - the reference's copy-pasted safety -> generate -> check -> explain -> confirm subtree is defined once
#    (`modification`), and so is the KNOWNO mapping (`map_known_task`), which the "not actually new" redirect
#    reuses instead of re-ticking the tree, and the question among candidates (`offer_candidates`);
#  - a proposed plan waits on the blackboard (`plan`); the user's answer is judged by an LLM yes/no check
#    on the next turn, not by keywords or a sentiment model;
#  - the feasibility check writes its reason in the same call, so the decline path costs no extra call.
#  - a known task with parameters is bound from the request before it runs (`fill_parameters`), and one
#    left open is asked about; the answer comes back through the first branch (the paper's tasks have none).
tree: bt_action
description: The paper's BT-ACTION tree (Ambiguous, Clear, Modification, Infeasible, Fallback).
prompts: prompts/bt_action.yaml
blackboard:
  plan: {description: A plan proposed to the user and awaiting confirmation (cleared once answered).}
  capable: {description: Whether the capability check said the request is within the robot's abilities.}

root:
  type: selector
  name: understand instruction
  children:
    - type: sequence
      name: answer to parameter question
      children:  # the answer to "Which X: ...?" runs the task with it; anything else is a new request
        - {type: fill_parameters, name: answer gives the value, answering: true}
        - {type: execute, name: execute task with the answer, bound: task_params, category: clear}
    - type: sequence
      name: answer to proposal
      children:
        - {type: key_exists, name: plan proposed, key: plan}
        - type: selector
          name: accept or reject
          children:
            - type: sequence
              name: accepted
              children:
                - {type: confirm, name: user agrees, prompt: user_agrees}
                - {type: execute, name: execute new plan, plan: plan, category: modification}
                - {type: unset_key, name: forget plan, key: plan}
            - type: sequence
              name: rejected
              children:
                - {type: unset_key, name: drop plan, key: plan}
                - type: say
                  name: ask for new request
                  category: modification
                  text: >-
                    I'm sorry I couldn't make what you wanted. Could you say your request again,
                    perhaps in other words?
                - {type: await_user, name: wait after rejection}

    - type: sequence
      name: ambiguous
      children:
        - {type: llm_check, name: is ambiguous, prompt: ambiguity, yes_means: ambiguous}
        - {type: llm_text, name: follow-up question, prompt: follow_up, output: reply}
        - {type: say, name: ask follow-up, text: "{{ reply }}", category: ambiguous}
        - {type: await_user, name: wait for clarification}

    - type: sequence
      name: clear
      children:
        - {type: llm_check, name: is known task, prompt: known_task, yes_means: clear}
        - {type: subtree, name: map to known task, ref: map_known_task}

    - type: sequence
      name: new plan
      children:
        # Physical first: chit-chat ("thanks!") must reach the fallback, not be declined as out of scope
        # (the paper's order, capability first, declines it; found by `bt-action eval --model oracle`).
        - {type: llm_check, name: is physical request, prompt: physical_request,
           yes_means: [clear, modification, infeasible], no_means: [fallback]}
        - {type: llm_check, name: is capable, prompt: capability, output: capable,
           yes_means: [clear, modification], no_means: [infeasible]}
        - type: selector
          name: new or known
          children:
            - type: sequence
              name: needs new plan
              children:
                - {type: llm_check, name: really needs new plan, prompt: needs_new_plan,
                   yes_means: modification, no_means: clear}
                - {type: subtree, name: make new plan, ref: modification}
            - type: sequence
              name: known after all
              children:
                - type: say
                  name: say known after all
                  text: >-
                    I first thought this needed a new set of steps, but on a second look it matches
                    something I already know how to do.
                - {type: subtree, name: map redirected request, ref: map_known_task}

    - type: selector
      name: fallback
      children:
        - type: sequence
          name: out of scope
          children:
            - {type: check_key, name: was not capable, key: capable, value: false}
            - {type: llm_text, name: decline out of scope, prompt: out_of_scope, output: reply}
            - {type: say, name: say out of scope, text: "{{ reply }}", category: infeasible}
            - {type: await_user, name: wait after out of scope}
        - type: sequence
          name: unclear
          children:
            - {type: llm_text, name: ask what is meant, prompt: fallback, output: reply}
            - {type: say, name: say fallback, text: "{{ reply }}", category: fallback}
            - {type: await_user, name: wait after fallback}

subtrees:
  map_known_task:
    type: selector
    name: known task mapping
    children:
      - type: sequence
        name: one candidate
        children:
          - {type: knowno, name: knowno mapping, prompt: task_options, task: task, candidates: candidates}
          - type: selector
            name: as is or modified
            children:
              - type: sequence
                name: as is
                children:
                  - {type: llm_check, name: mapping holds, prompt: mapping, yes_means: clear, no_means: modification}
                  - {type: fill_parameters, name: read the task's parameters, task: task}
                  - {type: execute, name: execute known task, task: task, bound: task_params, category: clear}
              - {type: subtree, name: known but modified, ref: modification}
      - {type: subtree, name: ask which task, ref: offer_candidates}

  # Also used by bt_action_plus.yaml (`ref: bt_action.yaml#offer_candidates`).
  offer_candidates:
    type: sequence
    name: offer candidates
    children:
      - type: say
        name: say candidates
        category: ambiguous
        text: >-
          {% if candidates | length == 1 %}{% if candidates[0].doing %}Shall I {{ candidates[0].title
          }}?{% else %}Did you mean the {{ candidates[0].title }}?{% endif %}{% elif candidates %}I found
          more than one thing that could fit. Which one do you mean? {% for c in candidates %}Option {{
          loop.index }}: {{ c.title }}. {% endfor %}Or would you like something else?{% else %}I couldn't quite understand your request. Could you tell me
          a bit more about what you would like?{% endif %}
      - {type: await_user, name: wait for choice}

  modification:
    type: selector
    name: modification
    children:
      - type: sequence
        name: infeasible
        children:
          - type: inverter
            name: not feasible
            children:
              - {type: llm_check, name: is feasible, prompt: feasibility, reason: decline_reason,
                 yes_means: [clear, modification], no_means: infeasible}
          - type: say
            name: decline request
            category: infeasible
            text: "I'm sorry, but I can't do that. {{ decline_reason }}"
          - {type: await_user, name: wait after decline}
      - type: selector
        name: propose plan
        children:
          - type: sequence
            name: plan passes
            children:
              - {type: llm_json, name: generate plan, prompt: generate_plan, schema: plan, output: plan}
              - {type: validate_plan, name: check new plan, plan: plan, errors: plan_errors}
              - {type: llm_text, name: explain plan, prompt: explain_plan, output: reply}
              - {type: say, name: say plan, text: "{{ reply }}", category: modification}
              - {type: await_user, name: wait for confirmation}
          - type: sequence
            name: plan fails
            children:
              - {type: unset_key, name: discard plan, key: plan}
              - type: say
                name: report failure
                category: modification
                text: >-
                  I ran into a problem while putting the steps together, so I can't do that as it
                  is. Would you like me to try again, or shall I do something else?
              - {type: await_user, name: wait after failure}
